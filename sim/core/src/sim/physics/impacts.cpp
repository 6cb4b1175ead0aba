// Impacts and velocity jumps of rigid feet (impacts.py): thesis 3.8 and the integrator's projection.
#include "sim/physics/impacts.hpp"

#include "common/errors.hpp"
#include "sim/physics/friction.hpp"
#include "sim/physics/inputs.hpp"
#include "sim/physics/unilateral.hpp"

namespace stickinsect {

void velocity_jump(CartesianSystem& system, const Vector& v, const Mask& mask, const Vector* target, Vector& v_after,
                   Vector& impulses) {
  if (count(mask) == 0) {
    v_after = v;
    impulses.resize(0);
    return;
  }
  const ContactFactor& contact = system.contact_factor(mask);
  Vector change = contact.J_c * v;
  if (target == nullptr)
    change = -change;
  else
    change = *target - change;
  impulses = system.solve_delassus(contact, change);
  const Vector jump = contact.M_inverse_J_cT * impulses;
  v_after = v + jump;
}

namespace {

struct ImpactPayload {
  Vector v_after;
};
using ImpactSolution = SetSolution<ImpactPayload>;

// The feet's velocities J v+ (N x 3), zero on the held rows.
void held_foot_velocities(const CartesianSystem& system, const Vector& v_after, const Rows& rows, FootMatrix& out) {
  const Vector stacked = system.foot_jacobian() * v_after;
  out = Eigen::Map<const FootMatrix>(stacked.data(), system.layout().n_feet, 3);
  for (int row : rows) out.data()[row] = 0.0;
}

}  // namespace

void impact(CartesianSystem& system, const ModelTerms& terms, const Mask& in_contact, Dynamics dynamics,
            bool unilateral, const FootMatrix* normals_in, std::optional<double> friction, const Mask* sliding,
            const FootMatrix* slip_directions, const Mask* may_slip, ImpactResult& result) {
  const Layout& layout = system.layout();
  const int n = layout.n_feet;
  friction = check_friction_dynamics(check_friction(friction), dynamics);
  const Mask& mask = check_contact_mask(n, in_contact);
  check_normals(n, normals_in);
  const FootMatrix& normals = normals_in != nullptr ? *normals_in : layout.up;
  const Vector& v = terms.v;
  system.reset(terms, dynamics == Dynamics::exact);
  result.has_friction = false;
  result.sliding.assign(n, false);
  result.slip_directions.setZero(n, 3);
  result.slipped.assign(n, false);
  result.released.assign(n, false);
  if (dynamics == Dynamics::thesis) {
    Vector xdot_after = system.cartesian_velocity(v);
    for (int k = 0; k < n; ++k)
      if (mask[k]) xdot_after.segment<3>(6 + 3 * k).setZero();
    const Matrix& P = system.J_inverse();
    result.v.noalias() = P * xdot_after;
    const Vector change = result.v - v;
    const Vector momentum = terms.M * change;
    const Vector implied = P.transpose() * momentum;
    result.impulses.setZero(n, 3);
    for (int k = 0; k < n; ++k)
      if (mask[k]) result.impulses.row(k) = implied.segment<3>(6 + 3 * k).transpose();
    result.in_contact = mask;
    return;
  }

  Rows rows;
  auto solve = [&](const Mask& active, ImpactSolution& out) {
    Vector constrained_impulses;
    velocity_jump(system, v, active, nullptr, out.payload.v_after, constrained_impulses);
    layout.contact_rows(active, rows);
    out.force.setZero(n, 3);
    for (std::size_t i = 0; i < rows.size(); ++i) out.force.data()[rows[i]] = constrained_impulses[i];
    held_foot_velocities(system, out.payload.v_after, rows, out.motion);
  };
  // Impulse tolerance: FORCE_TOLERANCE of the body weight acting for one second.
  const double impulse_tolerance = FORCE_TOLERANCE * layout.weight;
  if (friction) {
    Mask sliding_in;
    FootMatrix directions_in;
    friction_state(mask, sliding, slip_directions, sliding_in, directions_in);
    MixedSystem mixed;
    auto solve_sliding = [&](const Mask& active, const Mask& slide, const FootMatrix& directions, ImpactSolution& out) {
      if (count(slide) == 0) return solve(active, out);
      Mask stick(n);
      for (int k = 0; k < n; ++k) stick[k] = active[k] && !slide[k];
      mixed_system(system, stick, slide, normals, directions, *friction, mixed);
      const Vector rhs = -(mixed.C * v);
      const Vector lam = solve_mixed(mixed.A, rhs);
      const Vector jump = mixed.M_inverse_BT * lam;
      out.payload.v_after = v + jump;
      out.force = mixed_forces(n, mixed.rows, mixed.sliders, mixed.W, lam);
      held_foot_velocities(system, out.payload.v_after, mixed.rows, out.motion);
    };
    Mask may;
    if (may_slip != nullptr) may = check_contact_mask(n, *may_slip, "in_contact");
    FrictionalSet<ImpactPayload> set = frictional_active_set<ImpactPayload>(
        mask, sliding_in, directions_in, normals, *friction, solve_sliding, impulse_tolerance, VELOCITY_TOLERANCE,
        unilateral, may_slip != nullptr ? &may : nullptr);
    result.v = std::move(set.solution.payload.v_after);
    result.impulses = std::move(set.solution.force);
    result.in_contact = set.final;
    for (int k = 0; k < n; ++k) {
      result.released[k] = mask[k] && !set.final[k];
      result.slipped[k] = set.slide[k] && !sliding_in[k];
    }
    result.has_friction = true;
    result.sliding = std::move(set.slide);
    result.slip_directions = std::move(set.directions);
    return;
  }
  if (unilateral && count(mask) > 0) {
    auto [final_set, solution] = active_set<ImpactPayload>(mask, solve, normals, impulse_tolerance, VELOCITY_TOLERANCE);
    result.in_contact = std::move(final_set);
    result.v = std::move(solution.payload.v_after);
    result.impulses = std::move(solution.force);
  } else {
    ImpactSolution solution;
    solve(mask, solution);
    result.in_contact = mask;
    result.v = std::move(solution.payload.v_after);
    result.impulses = std::move(solution.force);
  }
  for (int k = 0; k < n; ++k) result.released[k] = mask[k] && !result.in_contact[k];
}

ImpactResult impact(CartesianSystem& system, const ModelTerms& terms, const Mask& in_contact,
                    const std::string& dynamics, bool unilateral, const FootMatrix* normals,
                    std::optional<double> friction, const Mask* sliding, const FootMatrix* slip_directions,
                    const Mask* may_slip) {
  const Dynamics mode = check_dynamics(dynamics);
  ImpactResult result;
  impact(system, terms, in_contact, mode, unilateral, normals, friction, sliding, slip_directions, may_slip, result);
  return result;
}

Vector project_velocity(CartesianSystem& system, const Vector& v, const Mask& in_contact,
                        const FootMatrix& target_foot_velocities, Dynamics dynamics, const Mask* sliding,
                        const FootMatrix* normals_in) {
  const Layout& layout = system.layout();
  const int n = layout.n_feet;
  if (count(in_contact) == 0) return v;
  Mask slide(n, false);
  int n_slide = 0;
  if (sliding != nullptr)
    for (int k = 0; k < n; ++k) n_slide += (slide[k] = (*sliding)[k] && in_contact[k]) ? 1 : 0;
  if (n_slide > 0 && system.with_inertia() && dynamics == Dynamics::exact) {
    const FootMatrix& normals = normals_in != nullptr ? *normals_in : layout.up;
    Mask stick(n);
    for (int k = 0; k < n; ++k) stick[k] = in_contact[k] && !slide[k];
    const FootMatrix zero = FootMatrix::Zero(n, 3);
    MixedSystem mixed;
    mixed_system(system, stick, slide, normals, zero, 0.0, mixed);
    const int n_rows = static_cast<int>(mixed.rows.size());
    Vector target(n_rows + n_slide);
    for (int i = 0; i < n_rows; ++i) target[i] = target_foot_velocities.data()[mixed.rows[i]];
    for (int s = 0; s < n_slide; ++s) {
      const int k = mixed.sliders[s];
      target[n_rows + s] = einsum_dot(normals, target_foot_velocities, k);
    }
    const Vector rhs = target - mixed.C * v;
    const Vector lam = solve_mixed(mixed.A, rhs);
    const Vector jump = mixed.M_inverse_BT * lam;
    return v + jump;
  }
  const Rows rows = layout.contact_rows(in_contact);
  Vector target(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) target[i] = target_foot_velocities.data()[rows[i]];
  if (dynamics == Dynamics::thesis || !system.with_inertia()) {
    Vector xdot = system.cartesian_velocity(v);
    for (std::size_t i = 0; i < rows.size(); ++i) xdot[6 + rows[i]] = target[i];
    return system.J_inverse() * xdot;
  }
  Vector v_after, impulses;
  velocity_jump(system, v, in_contact, &target, v_after, impulses);
  return v_after;
}

}  // namespace stickinsect
