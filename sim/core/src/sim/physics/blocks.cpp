// Blocks (sim/physics/blocks.py), the same levels and tie rules as the reference.
#include "sim/physics/blocks.hpp"

#include "common/errors.hpp"
#include "sim/physics/inputs.hpp"

#include <cmath>

namespace stickinsect {

namespace {

std::string table_list(const Blocks::Table& table) {
  std::string text = "[";
  for (Eigen::Index k = 0; k < table.rows(); ++k) text += (k ? ", " : "") + repr_floats(table.row(k).data(), 5);
  return text + "]";
}

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : x); }

}  // namespace

Blocks::Blocks(const Table& table, double base_height, double bevel) {
  if (table.rows() < 1)
    throw InvalidInputError(
        "blocks must be (M, 5) rows (x_min, x_max, y_min, y_max, top_height), M >= 1, got shape (0, 5)");
  if (!table.allFinite()) throw NonFiniteError("blocks must be finite, got " + table_list(table));
  base_height = checked_finite("base_height", base_height);
  for (Eigen::Index k = 0; k < table.rows(); ++k) {
    const auto row = table.row(k);
    if (!(row[0] < row[1] && row[2] < row[3] && row[4] > base_height))
      throw InvalidInputError("block " + repr_floats(row.data(), 5) +
                              " needs x_min < x_max, y_min < y_max and a top above the base " +
                              python_repr(base_height));
  }
  bevel = checked_positive("bevel", bevel);
  const Eigen::Index m = table.rows();
  centre_.setZero(m + 1, 3);
  rate_.setZero(m + 1, 3);
  reach_.resize(m + 1, 3);
  reach_.row(0).setConstant(base_height);
  for (Eigen::Index k = 0; k < m; ++k) {
    const double x_min = table(k, 0), x_max = table(k, 1), y_min = table(k, 2), y_max = table(k, 3), top = table(k, 4);
    const double rate = (top - base_height) / bevel;
    const double half_x = (x_max - x_min) / 2, half_y = (y_max - y_min) / 2;
    centre_.row(k + 1) << x_min + half_x, y_min + half_y, 0.0;
    rate_.row(k + 1) << rate, rate, 0.0;
    reach_.row(k + 1) << top + rate * half_x, top + rate * half_y, top;
  }
}

double Blocks::point_height(const Vector3& p) const {
  if (p.hasNaN()) return std::nan("");  // numpy's min and max propagate NaN
  double best = -INFINITY;
  for (Eigen::Index k = 0; k < reach_.rows(); ++k) {
    double level = INFINITY;
    for (int c = 0; c < 3; ++c) level = std::min(level, reach_(k, c) - rate_(k, c) * std::abs(p[c] - centre_(k, c)));
    best = std::max(best, level);
  }
  return best;
}

Vector3 Blocks::point_normal(const Vector3& p) const {
  if (p.hasNaN()) return Vector3::Constant(std::nan(""));
  // k: the first highest level (ties to the base, then the first block); on it the column of
  // the lowest entry, scanned z, y, x (ties to a top over a face).
  Eigen::Index k = 0;
  double best = -INFINITY;
  double levels[3] = {0.0, 0.0, 0.0};  // set by the first row (the base), which always exists
  int axis = 2;
  for (Eigen::Index row = 0; row < reach_.rows(); ++row) {
    double row_levels[3];
    for (int c = 0; c < 3; ++c) row_levels[c] = reach_(row, c) - rate_(row, c) * std::abs(p[c] - centre_(row, c));
    const double level = std::min(row_levels[0], std::min(row_levels[1], row_levels[2]));
    if (level > best) {
      best = level;
      k = row;
      for (int c = 0; c < 3; ++c) levels[c] = row_levels[c];
    }
  }
  for (int c = 1; c >= 0; --c)
    if (levels[c] < levels[axis]) axis = c;
  const double minus_slope = rate_(k, axis) * sign(p[axis] - centre_(k, axis));
  Vector3 n = Vector3::Zero();
  n[axis] = minus_slope;
  n[2] = 1.0;
  return n / std::sqrt(1.0 + minus_slope * minus_slope);
}

double Blocks::height(double x, double y) const { return point_height(Vector3(x, y, 0.0)); }

Vector3 Blocks::normal(double x, double y) const { return point_normal(Vector3(x, y, 0.0)); }

void Blocks::heights(const FootMatrix& points, Vector& out) const {
  out.resize(points.rows());
  for (Eigen::Index p = 0; p < points.rows(); ++p) out[p] = point_height(points.row(p).transpose());
}

void Blocks::normals(const FootMatrix& points, FootMatrix& out) const {
  out.resize(points.rows(), 3);
  for (Eigen::Index p = 0; p < points.rows(); ++p) out.row(p) = point_normal(points.row(p).transpose()).transpose();
}

}  // namespace stickinsect
