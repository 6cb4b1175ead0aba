// Python twin: sim/physics/touchdown.py.
// Touchdown location: when, within a step, a free foot reaches the ground (thesis 3.2.1;
// sim/physics/touchdown.py). The thesis notices a touchdown only at the start of the next step
// (3.2.1, step 1); the rigid integrator predicts each free foot's clearance over the step by the
// scheme's own quadratic in time and splits the step at the first root, so feet land on the ground.
#pragma once

#include "insect/robot.hpp"
#include "sim/physics/ground.hpp"

#include <string>

namespace stickinsect {

/// The time-stepping schemes (integrators.SCHEMES, the config's "scheme").
enum class Scheme { euler, semi_implicit };

/// "euler" or "semi_implicit"; InvalidInputError "scheme must be one of ('euler', 'semi_implicit'), got 'x'".
Scheme check_scheme(const std::string& scheme);

/// Ground normals below ``feet`` into ``out``; returns nullptr on flat ground (Python's None:
/// +z everywhere), else &out.
const FootMatrix* ground_normals(const Terrain& ground, const FootMatrix& feet, FootMatrix& out);

/// Components (N) of per-foot vectors (N x 3) along the normals (nullptr: +z).
void along_normals(const FootMatrix& vectors, const FootMatrix* normals, Vector& out);

/// Smallest s in (0, horizon] with c0 + c1 s + c2 s^2 = 0 (c0 > 0), else +inf.
double first_root(double c0, double c1, double c2, double horizon);

/// Buffers of locate_touchdown (sized on first use; no allocation after).
struct TouchdownWorkspace {
  FootMatrix normals, velocities;
  Vector clearance, velocity, drift, total, stacked;
};

/// Earliest time in (0, horizon] at which a free foot reaches the ground (touchdown.locate_touchdown).
/// The clearance follows the scheme's discrete motion to second order, c(s) = c0 + s cdot + s^2 k
/// with k = 1/2 (Jdot v)_n (Euler) or (J vdot)_n + 1/2 (Jdot v)_n (semi-implicit); only feet that
/// the bound c0 + h min(cdot, 0) + h^2 min(k, 0) does not keep above the ground get first_root.
/// ``cartesian_acceleration``: xddot (3.6, nv) at the start of the sub-step; ``free``: feet in
/// the air; ``tolerance``: feet at or below this clearance are already touching (not located).
/// Returns true and sets ``which`` (N) to the feet that reach the ground at ``time``; false
/// (Python's None) with ``time == horizon`` if none does within the horizon.
bool locate_touchdown(const ModelTerms& terms, const Vector& cartesian_acceleration, const Mask& free, double horizon,
                      const Terrain& ground, Scheme scheme, double tolerance, double& time, Mask& which,
                      TouchdownWorkspace& workspace);

}  // namespace stickinsect
