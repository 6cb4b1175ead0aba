// The Terrain interface's batch defaults and the message helpers (sim/physics/ground.py).
#include "sim/physics/ground.hpp"

#include "common/errors.hpp"
#include "sim/physics/inputs.hpp"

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

std::string repr_floats(const double* values, int size) {
  std::string text = "[";
  for (int k = 0; k < size; ++k) text += (k ? ", " : "") + python_repr(values[k]);
  return text + "]";
}

double checked_finite(const std::string& name, double value) {
  if (!std::isfinite(value)) throw InvalidInputError(name + " must be a finite number, got " + python_repr(value));
  return value;
}

double checked_positive(const std::string& name, double value) {
  if (!(std::isfinite(value) && value > 0))
    throw InvalidInputError(name + " must be a finite number > 0, got " + python_repr(value));
  return value;
}

}  // namespace stickinsect
