// Python twin: sim/physics/blocks.py.
// Axis-aligned blocks and steps on a flat base, with bevelled faces (sim/physics/blocks.py; the
// "steps" terrain is Blocks.staircase, built in Python and passed here as its block table).
#pragma once

#include "sim/physics/ground.hpp"

namespace stickinsect {

/// Block k = (x_min, x_max, y_min, y_max, top) on the plane z = base:
/// h(x, y) = max(base, max_k h_k), h_k = top_k - (top_k - base) d_k / bevel,
/// d_k = max(x_min - x, x - x_max, y_min - y, y - y_max, 0); written as the levels
/// reach - rate |p - centre| (row 0 the base), h = max over rows of the min over columns.
class Blocks final : public Terrain {
 public:
  using Table = Eigen::Matrix<double, Eigen::Dynamic, 5, Eigen::RowMajor>;
  /// The reference's Blocks(blocks, base_height, bevel), with its checks and messages.
  Blocks(const Table& blocks, double base_height = 0.0, double bevel = 2e-4);
  double height(double x, double y) const override;
  Vector3 normal(double x, double y) const override;
  void heights(const FootMatrix& points, Vector& out) const override;
  void normals(const FootMatrix& points, FootMatrix& out) const override;
  using Terrain::heights;
  using Terrain::normals;

 private:
  using Levels = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  double point_height(const Vector3& p) const;
  Vector3 point_normal(const Vector3& p) const;

  Levels centre_, rate_, reach_;  ///< (M + 1) x 3, row 0 the base
};

}  // namespace stickinsect
