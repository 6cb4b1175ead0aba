// Python twin: sim/physics/ground.py.
// The planes of sim/physics/ground.py: the thesis's horizontal ground (4.2.1) and a slope.
#pragma once

#include "sim/physics/ground.hpp"

#include <cmath>

namespace stickinsect {

/// The horizontal plane z = height (the thesis's ground, default z = 0).
class FlatGround final : public Terrain {
 public:
  /// Raises InvalidInputError "ground height must be finite, got <h>".
  explicit FlatGround(double height = 0.0);
  double height(double, double) const override { return height_; }
  Vector3 normal(double, double) const override { return Vector3::UnitZ(); }
  bool is_flat() const override { return true; }
  void heights(const FootMatrix& points, Vector& out) const override;
  void normals(const FootMatrix& points, FootMatrix& out) const override;
  using Terrain::heights;
  using Terrain::normals;
  double ground_height() const { return height_; }

 private:
  double height_;
};

/// The tilted plane z = height + x tan(angle_x) + y tan(angle_y), normal
/// (-tan(angle_x), -tan(angle_y), 1) / sqrt(1 + tan^2(angle_x) + tan^2(angle_y)) everywhere.
class Slope final : public Terrain {
 public:
  /// Raises InvalidInputError if an angle is not in (-pi/2, pi/2) or ``height`` is not finite.
  Slope(double angle_x, double angle_y = 0.0, double height = 0.0);
  /// height0 + (x, y) . gradient, fused as numpy's BLAS dot (OpenBLAS's FMA kernel) rounds it:
  /// fma(x, g0, y g1), so the core's heights equal the reference's bit for bit.
  double height(double x, double y) const override { return height0_ + std::fma(x, gradient_[0], y * gradient_[1]); }
  Vector3 normal(double, double) const override { return normal_; }
  bool is_flat() const override { return gradient_[0] == 0.0 && gradient_[1] == 0.0; }
  void heights(const FootMatrix& points, Vector& out) const override;
  void normals(const FootMatrix& points, FootMatrix& out) const override;
  using Terrain::heights;
  using Terrain::normals;

 private:
  double height0_;
  Eigen::Vector2d gradient_;
  Vector3 normal_;
};

}  // namespace stickinsect
