// Rigid-foot contact dynamics in the cartesian coordinates (rigid.py): thesis 3.2.1, Eqs. 3.4-3.7.
#include "sim/physics/rigid.hpp"

#include "common/errors.hpp"
#include "sim/physics/friction.hpp"
#include "sim/physics/inputs.hpp"
#include "sim/physics/unilateral.hpp"

namespace stickinsect {

Dynamics check_dynamics(const std::string& dynamics) {
  if (dynamics == "exact") return Dynamics::exact;
  if (dynamics == "thesis") return Dynamics::thesis;
  throw InvalidInputError("dynamics must be one of ('exact', 'thesis'), got '" + dynamics + "'");
}

std::optional<double> check_friction_dynamics(std::optional<double> mu, Dynamics dynamics) {
  if (mu && dynamics != Dynamics::exact)
    throw InvalidInputError("finite friction (mu = " + python_repr(*mu) +
                            ") needs dynamics 'exact'; the thesis's scheme has no contact forces");
  return mu;
}

namespace {

// The feet's Jdot v (3.6) as one vector of 3N (foot_drift is N x 3 row-major).
Eigen::Map<const Vector> flat_drift(const ModelTerms& terms) {
  return {terms.foot_drift.data(), terms.foot_drift.size()};
}

struct DynamicsPayload {
  Vector a;
  Vector xddot;
};
using DynamicsSolution = SetSolution<DynamicsPayload>;

// The per-foot motion of a solution: xddot[6:] as N x 3.
void feet_motion(const Vector& xddot, int n_feet, FootMatrix& motion) {
  motion = Eigen::Map<const FootMatrix>(xddot.data() + 6, n_feet, 3);
}

}  // namespace

// ---------------------------------------------------------------------------- exact
void exact_solve(CartesianSystem& system, const Vector& a0, VectorRef drift, const Mask& mask, Vector& a, Vector& xddot,
                 FootMatrix& forces) {
  const Layout& layout = system.layout();
  forces.setZero(layout.n_feet, 3);
  if (count(mask) > 0) {
    const ContactFactor& contact = system.contact_factor(mask);
    Vector rhs = -(contact.J_c * a0);
    for (std::size_t i = 0; i < contact.rows.size(); ++i) rhs[i] -= drift[contact.rows[i]];
    const Vector constrained_forces = system.solve_delassus(contact, rhs);
    const Vector change = contact.M_inverse_J_cT * constrained_forces;
    a = a0 + change;
    for (std::size_t i = 0; i < contact.rows.size(); ++i) forces.data()[contact.rows[i]] = constrained_forces[i];
    cartesian_acceleration(system, a, drift, contact.rows, xddot);
  } else {
    a = a0;
    cartesian_acceleration(system, a, drift, Rows{}, xddot);
  }
}

void exact_dynamics(CartesianSystem& system, const ModelTerms& terms, const Vector& tau, const Mask& mask,
                    bool unilateral, const FootMatrix& normals, std::optional<double> mu, const Mask* sliding,
                    const FootMatrix* directions, ContactDynamicsResult& result) {
  system.reset(terms, true);
  const Layout& layout = system.layout();
  const int n = layout.n_feet;
  const Eigen::Map<const Vector> drift = flat_drift(terms);
  Vector a0 = tau - terms.nonlinear_effects;  // M^-1 (tau - V - G)
  system.solve_mass_in_place(Eigen::Ref<Vector>(a0));

  const double force_tolerance = FORCE_TOLERANCE * layout.weight;
  const double motion_tolerance = ACCELERATION_TOLERANCE * layout.gravity;
  result.system = &system;
  result.unbalanced_force.setZero(layout.nv);
  if (mu) {
    Mask sliding_in;
    FootMatrix directions_in;
    friction_state(mask, sliding, directions, sliding_in, directions_in);
    auto solve_sliding = [&](const Mask& active, const Mask& slide, const FootMatrix& slide_directions,
                             DynamicsSolution& out) {
      if (count(slide) == 0) {
        exact_solve(system, a0, drift, active, out.payload.a, out.payload.xddot, out.force);
      } else {
        Mask stick(n);
        for (int k = 0; k < n; ++k) stick[k] = active[k] && !slide[k];
        sliding_solve(system, a0, drift, stick, slide, normals, slide_directions, *mu, out.payload.a, out.payload.xddot,
                      out.force);
      }
      feet_motion(out.payload.xddot, n, out.motion);
    };
    FrictionalSet<DynamicsPayload> set = frictional_active_set<DynamicsPayload>(
        mask, sliding_in, directions_in, normals, *mu, solve_sliding, force_tolerance, motion_tolerance, unilateral);
    result.in_contact = set.final;
    result.a = std::move(set.solution.payload.a);
    result.cartesian_acceleration = std::move(set.solution.payload.xddot);
    result.forces = std::move(set.solution.force);
    result.has_friction = true;
    result.slipped.assign(n, false);
    for (int k = 0; k < n; ++k) result.slipped[k] = set.slide[k] && !sliding_in[k];
    result.sliding = std::move(set.slide);
    result.slip_directions = std::move(set.directions);
  } else {
    auto solve = [&](const Mask& active, DynamicsSolution& out) {
      exact_solve(system, a0, drift, active, out.payload.a, out.payload.xddot, out.force);
      feet_motion(out.payload.xddot, n, out.motion);
    };
    if (unilateral && count(mask) > 0) {
      auto [final_set, solution] = active_set<DynamicsPayload>(mask, solve, normals, force_tolerance, motion_tolerance);
      result.in_contact = std::move(final_set);
      result.a = std::move(solution.payload.a);
      result.cartesian_acceleration = std::move(solution.payload.xddot);
      result.forces = std::move(solution.force);
    } else {
      result.in_contact = mask;
      exact_solve(system, a0, drift, mask, result.a, result.cartesian_acceleration, result.forces);
    }
    result.has_friction = false;
    result.sliding.assign(n, false);
    result.slip_directions.setZero(n, 3);
    result.slipped.assign(n, false);
  }
  result.released.assign(n, false);
  for (int k = 0; k < n; ++k) result.released[k] = mask[k] && !result.in_contact[k];
}

// ---------------------------------------------------------------------------- thesis
void thesis_dynamics(CartesianSystem& system, const ModelTerms& terms, const Vector& tau, const Mask& mask,
                     const FootMatrix& normals, ContactDynamicsResult& result) {
  system.reset(terms, false);
  const Layout& layout = system.layout();
  const int n = layout.n_feet, nv = layout.nv;
  const Matrix& P = system.J_inverse();
  Vector drift = Vector::Zero(nv);
  drift.tail(nv - 6) = flat_drift(terms);
  Vector a_unconstrained = tau - terms.nonlinear_effects;
  system.solve_mass_in_place(Eigen::Ref<Vector>(a_unconstrained));
  Vector& xddot = result.cartesian_acceleration;
  system.cartesian_velocity(a_unconstrained, xddot);  // J M^-1 (tau - V - G) + Jdot v
  xddot += drift;
  result.released.assign(n, false);
  result.in_contact.assign(n, false);
  for (int k = 0; k < n; ++k) {
    const double up = (xddot[6 + 3 * k] * normals(k, 0) + xddot[6 + 3 * k + 2] * normals(k, 2)) +
                      xddot[6 + 3 * k + 1] * normals(k, 1);  // einsum's order
    result.released[k] = mask[k] && up > 0.0;
    result.in_contact[k] = mask[k] && !result.released[k];
  }
  for (int k = 0; k < n; ++k)
    if (result.in_contact[k]) xddot.segment<3>(6 + 3 * k).setZero();
  const Vector rate = xddot - drift;
  result.a.noalias() = P * rate;
  Vector generalized = terms.M * result.a;
  generalized += terms.nonlinear_effects;
  generalized -= tau;
  const Vector residual = P.transpose() * generalized;  // J^-T (M a + V + G - tau)
  result.forces.setZero(n, 3);
  result.unbalanced_force = residual;
  for (int k = 0; k < n; ++k)
    if (result.in_contact[k]) {
      result.forces.row(k) = residual.segment<3>(6 + 3 * k).transpose();
      result.unbalanced_force.segment<3>(6 + 3 * k).setZero();
    }
  result.system = &system;
  result.has_friction = false;
  result.sliding.assign(n, false);
  result.slip_directions.setZero(n, 3);
  result.slipped.assign(n, false);
}

// ---------------------------------------------------------------------------- public API
void solve_contact_dynamics(CartesianSystem& system, const ModelTerms& terms, const Vector& tau, const Mask& mask,
                            Dynamics dynamics, bool unilateral, const FootMatrix* normals,
                            std::optional<double> friction, const Mask* sliding, const FootMatrix* slip_directions,
                            ContactDynamicsResult& result) {
  const FootMatrix& used = normals != nullptr ? *normals : system.layout().up;
  if (dynamics == Dynamics::exact)
    exact_dynamics(system, terms, tau, mask, unilateral, used, friction, sliding, slip_directions, result);
  else
    thesis_dynamics(system, terms, tau, mask, used, result);
}

ContactDynamicsResult contact_dynamics(CartesianSystem& system, const ModelTerms& terms, const Vector& tau,
                                       const Mask& in_contact, const std::string& dynamics, bool unilateral,
                                       const FootMatrix* normals, std::optional<double> friction, const Mask* sliding,
                                       const FootMatrix* slip_directions) {
  const Layout& layout = system.layout();
  const Dynamics mode = check_dynamics(dynamics);
  check_torque(layout.nv, tau);
  check_contact_mask(layout.n_feet, in_contact);
  check_normals(layout.n_feet, normals);
  friction = check_friction_dynamics(check_friction(friction), mode);
  if (sliding != nullptr) check_contact_mask(layout.n_feet, *sliding, "in_contact");
  ContactDynamicsResult result;
  solve_contact_dynamics(system, terms, tau, in_contact, mode, unilateral, normals, friction, sliding, slip_directions,
                         result);
  return result;
}

}  // namespace stickinsect
