// Python twin: sim/physics/heightfield.py.
// Heights sampled on a regular grid, bilinearly interpolated (sim/physics/heightfield.py; the
// "bumps" terrain is one, generated in Python by HeightField.random and passed here as its grid).
#pragma once

#include "sim/physics/ground.hpp"

#include <vector>

namespace stickinsect {

/// Node (i, j) at origin + (i dx, j dy), grid(j, i) (rows along y). In a cell, with u, w in
/// [0, 1]: h = h00 (1-u)(1-w) + h10 u (1-w) + h01 (1-u) w + h11 u w, written
/// h = a + b u + (c + d u) w; the normal is the bilinear patch's. Outside the grid "clamp"
/// continues the edge heights outwards (interpolation on the grid padded by one ring of edge
/// copies), "raise" throws InvalidInputError naming the point.
class HeightField final : public Terrain {
 public:
  using Grid = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  /// The reference's HeightField(grid, spacing, origin, outside): ``grid`` (ny, nx), ny, nx >= 2,
  /// finite (NonFiniteError otherwise); spacing (dx, dy) > 0; origin (x0, y0); outside "clamp"
  /// or "raise".
  HeightField(const Grid& grid, const Eigen::Vector2d& spacing, const Eigen::Vector2d& origin,
              const std::string& outside = "clamp");
  double height(double x, double y) const override;
  Vector3 normal(double x, double y) const override;
  void heights(const FootMatrix& points, Vector& out) const override;
  void normals(const FootMatrix& points, FootMatrix& out) const override;
  using Terrain::heights;
  using Terrain::normals;

 private:
  struct Cell {
    double a, b, c, d;
  };
  /// The padded cell of (x, y, z) and the in-cell (u, w); NaN (u, w) and cell 0 for NaN points.
  const Cell& locate(double x, double y, double z, double& u, double& w) const;

  Grid grid_;
  Eigen::Vector2d spacing_, origin_, offset_, highest_, minus_inverse_;
  bool clamp_;
  int nx_, ny_;
  std::vector<Cell> cells_;  ///< (ny + 1) x (nx + 1) padded cells, row-major
};

}  // namespace stickinsect
