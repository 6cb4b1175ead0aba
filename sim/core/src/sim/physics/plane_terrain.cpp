// FlatGround and Slope (sim/physics/ground.py), with the reference's checks and messages.
#include "sim/physics/plane_terrain.hpp"

#include "common/errors.hpp"
#include "sim/physics/inputs.hpp"

#include <cmath>

namespace stickinsect {

FlatGround::FlatGround(double height) : height_(height) {
  if (!std::isfinite(height)) throw InvalidInputError("ground height must be finite, got " + python_repr(height));
}

void FlatGround::heights(const FootMatrix& points, Vector& out) const { out.setConstant(points.rows(), height_); }

void FlatGround::normals(const FootMatrix& points, FootMatrix& out) const {
  out.resize(points.rows(), 3);
  out.col(0).setZero();
  out.col(1).setZero();
  out.col(2).setOnes();
}

Slope::Slope(double angle_x, double angle_y, double height) {
  const char* names[2] = {"angle_x", "angle_y"};
  const double angles[2] = {angle_x, angle_y};
  for (int k = 0; k < 2; ++k)
    if (!(std::abs(checked_finite(names[k], angles[k])) < M_PI / 2))
      throw InvalidInputError(std::string("slope ") + names[k] + " must be in (-pi/2, pi/2) rad, got " +
                              python_repr(angles[k]));
  height0_ = checked_finite("slope height", height);
  gradient_ << std::tan(angle_x), std::tan(angle_y);
  const double scale = std::sqrt(1.0 + (gradient_[0] * gradient_[0] + gradient_[1] * gradient_[1]));
  normal_ << -gradient_[0] / scale, -gradient_[1] / scale, 1.0 / scale;
}

void Slope::heights(const FootMatrix& points, Vector& out) const {
  out.resize(points.rows());
  for (Eigen::Index k = 0; k < points.rows(); ++k) out[k] = height(points(k, 0), points(k, 1));
}

void Slope::normals(const FootMatrix& points, FootMatrix& out) const {
  out.resize(points.rows(), 3);
  for (Eigen::Index k = 0; k < points.rows(); ++k) out.row(k) = normal_.transpose();
}

}  // namespace stickinsect
