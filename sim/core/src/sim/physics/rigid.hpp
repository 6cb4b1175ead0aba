// Python twin: sim/physics/rigid.py.
// Rigid-foot contact dynamics in the cartesian coordinates (thesis 3.2.1, Eqs. 3.4-3.7)
// (sim/physics/rigid.py, the reference; names are the Python ones).
//
// "thesis": Eq. 3.7 and the three-step scheme of 3.2.1 literally: xddot0 = J M^-1 (tau - V - G)
//   + Jdot v for all coordinates; the rows of grounded feet are set to zero unless their normal
//   component is upward (then the foot lifts); vdot = J^-1 (xddot - Jdot v). The forces returned
//   are those the zeroed rows imply, (J^-T (M vdot + V + G - tau))_c, and the same expression on
//   the free rows is the unbalanced_force.
// "exact": Lambda xddot = g + S_c^T f with xddot_c = 0, solved in v: f = -G_c^-1 (J_c a0 +
//   Jdot_c v), vdot = a0 + M^-1 J_c^T f, a0 = M^-1 (tau - V - G) (pinocchio.constraintDynamics
//   for 3D point contacts at the feet); unilateral by an active set, Coulomb sliding with mu.
#pragma once

#include <optional>
#include <string>

#include "sim/physics/cartesian.hpp"

namespace stickinsect {

/// The rigid-contact dynamics (rigid.DYNAMICS_MODES, the config's "dynamics").
enum class Dynamics { exact, thesis };

/// "exact" or "thesis"; throws InvalidInputError ("dynamics must be one of ('exact', 'thesis'), got 'x'").
Dynamics check_dynamics(const std::string& dynamics);
/// mu (checked by the caller), after checking that dynamics can carry friction
/// (InvalidInputError "finite friction (mu = 0.5) needs dynamics 'exact'; ...").
std::optional<double> check_friction_dynamics(std::optional<double> mu, Dynamics dynamics);

/// The outcome of one contact-dynamics evaluation (rigid.ContactDynamicsResult).
struct ContactDynamicsResult {
  Vector a;                           ///< vdot (nv): body twist rate, then joint accelerations
  FootMatrix forces;                  ///< N x 3, the ground's force on each foot (I), zero off contact
  Mask in_contact;                    ///< the contact set used (input minus released feet)
  Mask released;                      ///< feet given as in contact and released
  Vector cartesian_acceleration;      ///< xddot of (3.6) (nv)
  Vector unbalanced_force;            ///< J^-T (M a + V + G - tau) on the free rows (thesis), else zero
  CartesianSystem* system = nullptr;  ///< the factorisations at this state (the caller's system)
  bool has_friction = false;          ///< false: the reference's sliding/slip_directions/slipped are None
  Mask sliding;                       ///< feet of in_contact that slide (all false without friction)
  FootMatrix slip_directions;         ///< N x 3, unit direction d of the friction force of sliding feet
  Mask slipped;                       ///< feet that were sticking on entry and started to slide here
};

/// (vdot, xddot, forces) for one contact set (rigid.exact_solve); drift is Jdot v of the feet (3N).
void exact_solve(CartesianSystem& system, const Vector& a0, VectorRef drift, const Mask& mask, Vector& a, Vector& xddot,
                 FootMatrix& forces);

/// The exact dynamics on checked inputs (rigid.exact_dynamics): resets system to terms.
/// mu nullopt: no friction; sliding / directions nullptr: none sliding.
void exact_dynamics(CartesianSystem& system, const ModelTerms& terms, const Vector& tau, const Mask& mask,
                    bool unilateral, const FootMatrix& normals, std::optional<double> mu, const Mask* sliding,
                    const FootMatrix* directions, ContactDynamicsResult& result);

/// Eq. 3.7 with step 3 of the scheme in 3.2.1 (rigid.thesis_dynamics): resets system to terms.
void thesis_dynamics(CartesianSystem& system, const ModelTerms& terms, const Vector& tau, const Mask& mask,
                     const FootMatrix& normals, ContactDynamicsResult& result);

/// contact_dynamics on checked inputs (rigid.solve_contact_dynamics); normals nullptr: +z.
/// system is reset to terms and result.system points to it. Throws SingularJacobianError,
/// SolverError.
void solve_contact_dynamics(CartesianSystem& system, const ModelTerms& terms, const Vector& tau, const Mask& mask,
                            Dynamics dynamics, bool unilateral, const FootMatrix* normals,
                            std::optional<double> friction, const Mask* sliding, const FootMatrix* slip_directions,
                            ContactDynamicsResult& result);

/// Generalized acceleration and contact forces from precomputed model terms (rigid.contact_dynamics):
/// checks tau, the mask, the normals, dynamics and friction first (InvalidInputError, NonFiniteError).
ContactDynamicsResult contact_dynamics(CartesianSystem& system, const ModelTerms& terms, const Vector& tau,
                                       const Mask& in_contact, const std::string& dynamics = "exact",
                                       bool unilateral = true, const FootMatrix* normals = nullptr,
                                       std::optional<double> friction = std::nullopt, const Mask* sliding = nullptr,
                                       const FootMatrix* slip_directions = nullptr);

}  // namespace stickinsect
