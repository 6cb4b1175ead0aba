// Python twin: sim/physics/impacts.py.
// Impacts and velocity jumps of rigid feet (thesis 3.8 and the integrator's projection)
// (sim/physics/impacts.py, the reference; names are the Python ones).
//
// "thesis": (3.8) literally, the held feet's rows of xdot = J v zeroed and v+ = J^-1 xdot.
// "exact": the inelastic impulse Lambda (xdot+ - xdot-) = S_c^T p with xdot+_c = 0, solved in v as
// M (v+ - v-) = J_c^T p, J_c v+ = 0 (pinocchio.impulseDynamics with zero restitution), unilateral
// and with Coulomb friction as the contact forces. The same jump with a nonzero target velocity
// is the semi-implicit integrator's projection of the grounded feet (project_velocity).
#pragma once

#include <optional>

#include "sim/physics/cartesian.hpp"
#include "sim/physics/rigid.hpp"

namespace stickinsect {

/// The outcome of an impact (3.8) (impacts.ImpactResult).
struct ImpactResult {
  Vector v;                   ///< post-impact generalized velocity
  FootMatrix impulses;        ///< N x 3, the ground's impulse on each foot (N s, I); thesis: implied
  Mask in_contact;            ///< feet held after the impact
  Mask released;              ///< feet of the requested set let go (exact, unilateral)
  bool has_friction = false;  ///< false: the reference's sliding/slip_directions/slipped are None
  Mask sliding;
  FootMatrix slip_directions;
  Mask slipped;
};

/// (v+, p) of the jump Lambda (xdot+ - xdot-) = S_c^T p with xdot+_c = target
/// (impacts.velocity_jump): p = G_c^-1 (target - J_c v-), v+ = v- + M^-1 J_c^T p. target
/// nullptr: zero (inelastic impact); otherwise the 3 n_c values of the held rows. p is empty
/// when no foot is held.
void velocity_jump(CartesianSystem& system, const Vector& v, const Mask& mask, const Vector* target, Vector& v_after,
                   Vector& impulses);

/// Post-impact velocity when the feet of in_contact are held on the ground (impacts.impact).
/// The pre-impact velocity is terms.v; system is reset to terms (with_inertia for "exact").
/// in_contact: every foot held after the impact (touching now and already down). may_slip
/// (nullptr: all held feet): the feet whose impulse the friction cone limits. Checks dynamics,
/// friction, the mask and the normals. Throws InvalidInputError, SingularJacobianError, SolverError.
void impact(CartesianSystem& system, const ModelTerms& terms, const Mask& in_contact, Dynamics dynamics,
            bool unilateral, const FootMatrix* normals, std::optional<double> friction, const Mask* sliding,
            const FootMatrix* slip_directions, const Mask* may_slip, ImpactResult& result);
ImpactResult impact(CartesianSystem& system, const ModelTerms& terms, const Mask& in_contact,
                    const std::string& dynamics = "exact", bool unilateral = true, const FootMatrix* normals = nullptr,
                    std::optional<double> friction = std::nullopt, const Mask* sliding = nullptr,
                    const FootMatrix* slip_directions = nullptr, const Mask* may_slip = nullptr);

/// v with the grounded feet's velocities set to targets, at the state of system
/// (impacts.project_velocity): exact dynamics by the inertia-weighted jump (reusing the
/// Delassus factor of the dynamics), thesis by overwriting the rows of xdot (3.8).
/// target_foot_velocities: N x 3, only the rows of grounded feet are read (others may be NaN).
/// sliding (nullptr: none): grounded feet of which only the normal velocity is set, to the
/// target's normal component. normals nullptr: +z.
Vector project_velocity(CartesianSystem& system, const Vector& v, const Mask& in_contact,
                        const FootMatrix& target_foot_velocities, Dynamics dynamics = Dynamics::exact,
                        const Mask* sliding = nullptr, const FootMatrix* normals = nullptr);

}  // namespace stickinsect
