// HeightField (sim/physics/heightfield.py), the same arithmetic in the same order.
#include "sim/physics/heightfield.hpp"

#include "common/errors.hpp"
#include "sim/physics/inputs.hpp"

#include <algorithm>
#include <cmath>

namespace stickinsect {

HeightField::HeightField(const Grid& grid, const Eigen::Vector2d& spacing, const Eigen::Vector2d& origin,
                         const std::string& outside)
    : grid_(grid), spacing_(spacing), origin_(origin) {
  if (grid.rows() < 2 || grid.cols() < 2)
    throw InvalidInputError("heights must be a 2-D (ny, nx) array of at least 2x2, got shape (" +
                            std::to_string(grid.rows()) + ", " + std::to_string(grid.cols()) + ")");
  if (!grid.allFinite()) throw NonFiniteError("heights hold non-finite values");
  if (!(spacing.allFinite() && (spacing.array() > 0).all()))
    throw InvalidInputError("spacing must be finite and > 0, got " + repr_floats(spacing.data(), 2));
  if (!origin.allFinite())
    throw InvalidInputError("origin must be two finite numbers (x, y), got " + repr_floats(origin.data(), 2));
  if (outside != "clamp" && outside != "raise")
    throw InvalidInputError("outside must be one of ('clamp', 'raise'), got '" + outside + "'");
  clamp_ = outside == "clamp";
  ny_ = static_cast<int>(grid.rows());
  nx_ = static_cast<int>(grid.cols());
  offset_ = origin.cwiseQuotient(spacing).array() - 1.0;
  highest_ << nx_ + 0.5, ny_ + 0.5;
  minus_inverse_ << -1.0 / spacing[0], -1.0 / spacing[1];
  auto padded = [&](int row, int col) {
    return grid(std::clamp(row - 1, 0, ny_ - 1), std::clamp(col - 1, 0, nx_ - 1));
  };
  cells_.resize(static_cast<size_t>(ny_ + 1) * (nx_ + 1));
  for (int j = 0; j <= ny_; ++j)
    for (int i = 0; i <= nx_; ++i) {
      const double h00 = padded(j, i), h10 = padded(j, i + 1), h01 = padded(j + 1, i), h11 = padded(j + 1, i + 1);
      cells_[static_cast<size_t>(j) * (nx_ + 1) + i] = {h00, h10 - h00, h01 - h00, h11 - h10 - h01 + h00};
    }
}

const HeightField::Cell& HeightField::locate(double x, double y, double z, double& u, double& w) const {
  double ux = x / spacing_[0] - offset_[0];
  double uy = y / spacing_[1] - offset_[1];
  if (!clamp_ && (ux < 1.0 || uy < 1.0 || ux > highest_[0] - 0.5 || uy > highest_[1] - 0.5)) {
    const double point[3] = {x, y, z};
    const double far_x = origin_[0] + (nx_ - 1) * spacing_[0], far_y = origin_[1] + (ny_ - 1) * spacing_[1];
    throw InvalidInputError("point " + repr_floats(point, 3) + " is outside the height field [" +
                            python_repr(origin_[0]) + ", " + python_repr(far_x) + "] x [" + python_repr(origin_[1]) +
                            ", " + python_repr(far_y) + "] m");
  }
  if (std::isnan(ux) || std::isnan(uy)) {  // numpy: NaN heights and normals (mode="clip" cell 0)
    u = w = std::nan("");
    return cells_[0];
  }
  ux = std::min(std::max(ux, 0.5), highest_[0]);
  uy = std::min(std::max(uy, 0.5), highest_[1]);
  const int i = static_cast<int>(ux), j = static_cast<int>(uy);
  u = ux - i;
  w = uy - j;
  return cells_[static_cast<size_t>(j) * (nx_ + 1) + i];
}

double HeightField::height(double x, double y) const {
  double u, w;
  const Cell& k = locate(x, y, 0.0, u, w);
  return k.a + k.b * u + (k.c + k.d * u) * w;
}

Vector3 HeightField::normal(double x, double y) const {
  double u, w;
  const Cell& k = locate(x, y, 0.0, u, w);
  Vector3 n((k.b + k.d * w) * minus_inverse_[0], (k.c + k.d * u) * minus_inverse_[1], 1.0);
  const double norm = std::sqrt(numpy_row_dot(n[0], n[1], n[2], n[0], n[1], n[2]));
  return n / norm;
}

void HeightField::heights(const FootMatrix& points, Vector& out) const {
  out.resize(points.rows());
  for (Eigen::Index p = 0; p < points.rows(); ++p) {
    double u, w;
    const Cell& k = locate(points(p, 0), points(p, 1), points(p, 2), u, w);
    out[p] = k.a + k.b * u + (k.c + k.d * u) * w;
  }
}

void HeightField::normals(const FootMatrix& points, FootMatrix& out) const {
  out.resize(points.rows(), 3);
  for (Eigen::Index p = 0; p < points.rows(); ++p) {
    double u, w;
    const Cell& k = locate(points(p, 0), points(p, 1), points(p, 2), u, w);
    const double nx = (k.b + k.d * w) * minus_inverse_[0], ny = (k.c + k.d * u) * minus_inverse_[1];
    const double norm = std::sqrt(numpy_row_dot(nx, ny, 1.0, nx, ny, 1.0));
    out(p, 0) = nx / norm;
    out(p, 1) = ny / norm;
    out(p, 2) = 1.0 / norm;
  }
}

}  // namespace stickinsect
