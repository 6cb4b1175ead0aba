// Python twin: sim/physics/ground.py.
// The ground the feet stand on (sim/physics/ground.py's Terrain): a surface z = h(x, y) in the
// inertial frame with its unit upward normal n = (-dh/dx, -dh/dy, 1) / sqrt(1 + |grad h|^2).
// A foot's clearance is its height above the terrain (positive in the air). The kinds live one
// per file: sim/physics/plane_terrain.hpp (FlatGround, Slope), sim/physics/heightfield.hpp, sim/physics/blocks.hpp.
#pragma once

#include "insect/robot.hpp"

#include <string>

namespace stickinsect {

/// A ground surface z = height(x, y); every height is continuous in (x, y) (touchdown location
/// needs a foot moving sideways to see the ground rise gradually).
class Terrain {
 public:
  virtual ~Terrain() = default;

  /// Ground height (m) below the point (x, y).
  virtual double height(double x, double y) const = 0;
  /// Unit upward normal of the ground at (x, y).
  virtual Vector3 normal(double x, double y) const = 0;
  /// True if the normal is +z everywhere (the contact code then skips normals: Python's None).
  virtual bool is_flat() const { return false; }

  /// Heights below each row of ``points`` (N x 3) into ``out`` (N); one virtual call per batch.
  virtual void heights(const FootMatrix& points, Vector& out) const;
  /// Unit normals below each row of ``points`` into ``out`` (N x 3).
  virtual void normals(const FootMatrix& points, FootMatrix& out) const;
  /// Height of each point above the ground (negative below it): z - h.
  void clearances(const FootMatrix& points, Vector& out) const;
  /// The ground points vertically below (or above) ``points``: (x, y, h(x, y)).
  void surface_points(const FootMatrix& points, FootMatrix& out) const;

  // Allocating conveniences (bindings and tests).
  Vector heights(const FootMatrix& points) const;
  FootMatrix normals(const FootMatrix& points) const;
  Vector clearances(const FootMatrix& points) const;
  FootMatrix surface_points(const FootMatrix& points) const;
};

/// a . b of two 3-vectors as numpy's einsum("ki,ki->k") rounds it: its two-lane SIMD loop sums
/// (a0 b0 + a2 b2) + a1 b1 (checked bit for bit against numpy 2 on x86-64).
inline double numpy_row_dot(double a0, double a1, double a2, double b0, double b1, double b2) {
  return (a0 * b0 + a2 * b2) + a1 * b1;
}

/// ``str(list)`` of Python floats: "[1.0, 2.5]" (each as python_repr of sim/physics/inputs.hpp).
std::string repr_floats(const double* values, int size);

/// ``value`` if finite, else InvalidInputError "<name> must be a finite number, got <value>"
/// (ground.py's checked_finite).
double checked_finite(const std::string& name, double value);
/// ``value`` if finite and > 0 (ground.py's checked_positive).
double checked_positive(const std::string& name, double value);

}  // namespace stickinsect
