// The Terrain interface's batch defaults and the message helpers (sim/physics/ground.py).
#include "terrain.hpp"

#include "errors.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace stickinsect {

void Terrain::heights(const FootMatrix& points, Vector& out) const {
  out.resize(points.rows());
  for (Eigen::Index k = 0; k < points.rows(); ++k) out[k] = height(points(k, 0), points(k, 1));
}

void Terrain::normals(const FootMatrix& points, FootMatrix& out) const {
  out.resize(points.rows(), 3);
  for (Eigen::Index k = 0; k < points.rows(); ++k) out.row(k) = normal(points(k, 0), points(k, 1)).transpose();
}

void Terrain::clearances(const FootMatrix& points, Vector& out) const {
  heights(points, out);
  for (Eigen::Index k = 0; k < points.rows(); ++k) out[k] = points(k, 2) - out[k];
}

void Terrain::surface_points(const FootMatrix& points, FootMatrix& out) const {
  // heights() writes a Vector: reuse a thread-local buffer (no allocation once sized).
  thread_local Vector buffer;
  heights(points, buffer);
  out = points;
  out.col(2) = buffer;
}

Vector Terrain::heights(const FootMatrix& points) const {
  Vector out;
  heights(points, out);
  return out;
}

FootMatrix Terrain::normals(const FootMatrix& points) const {
  FootMatrix out;
  normals(points, out);
  return out;
}

Vector Terrain::clearances(const FootMatrix& points) const {
  Vector out;
  clearances(points, out);
  return out;
}

FootMatrix Terrain::surface_points(const FootMatrix& points) const {
  FootMatrix out;
  surface_points(points, out);
  return out;
}

std::string repr_float(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  // Shortest round-trip digits in scientific form: [-]d[.ddd]e(+|-)XX.
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::scientific);
  std::string text(buffer, result.ptr);
  std::string sign;
  if (text[0] == '-') {
    sign = "-";
    text.erase(0, 1);
  }
  const auto e = text.find('e');
  const int exponent = std::atoi(text.c_str() + e + 1);
  std::string digits = text.substr(0, e);
  if (digits.size() > 1) digits.erase(1, 1);  // drop the point
  const int n = static_cast<int>(digits.size());
  if (exponent < -4 || exponent >= 16) {
    std::string mantissa = digits.substr(0, 1);
    if (n > 1) mantissa += "." + digits.substr(1);
    std::string exp = std::to_string(std::abs(exponent));
    if (exp.size() < 2) exp = "0" + exp;
    return sign + mantissa + "e" + (exponent < 0 ? "-" : "+") + exp;
  }
  if (exponent < 0) return sign + "0." + std::string(-exponent - 1, '0') + digits;
  if (n <= exponent + 1) return sign + digits + std::string(exponent + 1 - n, '0') + ".0";
  return sign + digits.substr(0, exponent + 1) + "." + digits.substr(exponent + 1);
}

std::string repr_floats(const double* values, int size) {
  std::string text = "[";
  for (int k = 0; k < size; ++k) text += (k ? ", " : "") + repr_float(values[k]);
  return text + "]";
}

double checked_finite(const std::string& name, double value) {
  if (!std::isfinite(value)) throw InvalidInputError(name + " must be a finite number, got " + repr_float(value));
  return value;
}

double checked_positive(const std::string& name, double value) {
  if (!(std::isfinite(value) && value > 0))
    throw InvalidInputError(name + " must be a finite number > 0, got " + repr_float(value));
  return value;
}

}  // namespace stickinsect
