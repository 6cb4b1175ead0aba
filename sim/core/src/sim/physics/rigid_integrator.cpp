// RigidIntegrator (sim/physics/integrators.py): the same sub-step loop, touchdown handling,
// schemes and sliding updates, in the same order.
#include "sim/physics/rigid_integrator.hpp"

#include "common/errors.hpp"
#include "sim/physics/applied_force.hpp"
#include "sim/physics/friction.hpp"
#include "sim/physics/inputs.hpp"
#include "sim/physics/plane_terrain.hpp"

#include <cmath>
#include <utility>

namespace stickinsect {

namespace {

bool any(const Mask& mask) {
  for (bool b : mask)
    if (b) return true;
  return false;
}

void or_into(Mask& target, const Mask& source) {
  for (size_t k = 0; k < target.size(); ++k) target[k] = target[k] || source[k];
}

std::optional<double> none_if_nan(std::optional<double> friction) {
  if (friction && std::isnan(*friction)) return std::nullopt;
  return friction;
}

}  // namespace

RigidIntegrator::RigidIntegrator(const Robot& robot, Scheme scheme, Dynamics dynamics,
                                 std::shared_ptr<const Terrain> terrain, bool locate_touchdown,
                                 double contact_tolerance, std::optional<double> friction,
                                 std::vector<std::string> leg_names)
    : robot_(robot),
      scheme_(scheme),
      dynamics_mode_(dynamics),
      ground_(terrain ? std::move(terrain) : std::make_shared<FlatGround>()),
      locate_touchdown_(locate_touchdown),
      contact_tolerance_(contact_tolerance),
      friction_(check_friction_dynamics(check_friction(none_if_nan(friction)), dynamics)),
      max_substeps_(2 * robot.n_feet + 4),
      layout_(robot, std::move(leg_names)),
      system_(layout_),
      data_(robot) {
  if (!(std::isfinite(contact_tolerance) && contact_tolerance >= 0.0))
    throw InvalidInputError("contact_tolerance must be finite and >= 0, got " + python_repr(contact_tolerance));
}

RigidIntegrator::RigidIntegrator(const Robot& robot, const std::string& scheme, const std::string& dynamics,
                                 std::shared_ptr<const Terrain> terrain, bool locate_touchdown,
                                 double contact_tolerance, std::optional<double> friction,
                                 std::vector<std::string> leg_names)
    : RigidIntegrator(robot, check_scheme(scheme), check_dynamics(dynamics), std::move(terrain), locate_touchdown,
                      contact_tolerance, friction, std::move(leg_names)) {}

void RigidIntegrator::compute_terms(const Vector& q, const Vector& v, ModelTerms& terms) {
  stickinsect::compute_terms(robot_, data_, q, v, terms);
}

ContactState RigidIntegrator::initial_state(const ModelTerms& terms, double tolerance) const {
  return ContactState::from_feet(terms.foot_positions, *ground_, tolerance);
}

void RigidIntegrator::foot_velocities(const ModelTerms& terms) {
  // ModelTerms::foot_velocities' product (the same bits), into the integrator's buffers.
  stacked_.noalias() = terms.foot_jacobians * terms.v;
  velocities_ = Eigen::Map<const FootMatrix>(stacked_.data(), robot_.n_feet, 3);
}

ModelTerms& RigidIntegrator::other_terms(const ModelTerms* current) {
  return current == &result_.terms ? spare_terms_ : result_.terms;
}

bool RigidIntegrator::touchdown(const ModelTerms*& terms_in, ContactState& state, const Mask* due) {
  const ModelTerms& terms = *terms_in;
  const FootMatrix& feet = terms.foot_positions;
  const int n = robot_.n_feet;
  ground_->clearances(feet, clearance_);
  near_.resize(n);
  bool some = false;
  for (int k = 0; k < n; ++k) {
    near_[k] = !state.in_contact[k] && (clearance_[k] <= contact_tolerance_ || (due && (*due)[k]));
    some |= near_[k];
  }
  if (!some) return false;  // cheap exit: no free foot at the ground
  const FootMatrix* normals = ground_normals(*ground_, feet, normals_);
  foot_velocities(terms);
  along_normals(velocities_, normals, along_);
  touching_.resize(n);
  some = false;
  for (int k = 0; k < n; ++k) {
    touching_[k] = near_[k] && along_[k] < 0.0;
    some |= touching_[k];
  }
  if (!some) return false;
  held_.resize(n);
  for (int k = 0; k < n; ++k) held_[k] = state.in_contact[k] || touching_[k];
  // Feet already down stay held through the instant of the impact (bilateral, as
  // pinocchio.impulseDynamics); whether they lift off is decided by the contact forces right after.
  impact(system_, terms, held_, dynamics_mode_, false, normals, friction_, &state.sliding, &state.slip_directions,
         &touching_, impact_);
  touched_.resize(n);
  released_.resize(n);
  for (int k = 0; k < n; ++k) {
    touched_[k] = touching_[k] && impact_.in_contact[k];
    released_[k] = impact_.released[k] && !touching_[k];
  }
  ground_->surface_points(feet, surface_);
  state.put_down(touched_, surface_);
  state.lift(impact_.released);
  if (impact_.has_friction) state.set_sliding(impact_.sliding, impact_.slip_directions);
  ModelTerms& next = other_terms(terms_in);
  stickinsect::compute_terms(robot_, data_, terms.q, impact_.v, next);
  terms_in = &next;
  return true;
}

void RigidIntegrator::update_sliding(const ModelTerms& terms, ContactState& state) {
  if (!any(state.sliding)) return;
  const FootMatrix& feet = terms.foot_positions;
  const int n = robot_.n_feet;
  ground_->surface_points(feet, surface_);
  for (int k = 0; k < n; ++k)
    if (state.sliding[k]) state.anchors.row(k) = surface_.row(k);
  ground_->normals(feet, normals_);
  foot_velocities(terms);
  const FootMatrix slip = tangential_parts(velocities_, normals_);
  speed_.resize(n);
  may_stop_.resize(n);
  for (int k = 0; k < n; ++k) {
    // np.linalg.norm(axis=1): sqrt of the sum of squares in order; the einsum's SIMD order.
    speed_[k] = std::sqrt(slip(k, 0) * slip(k, 0) + slip(k, 1) * slip(k, 1) + slip(k, 2) * slip(k, 2));
    const double along_friction = numpy_row_dot(slip(k, 0), slip(k, 1), slip(k, 2), state.slip_directions(k, 0),
                                                state.slip_directions(k, 1), state.slip_directions(k, 2));
    may_stop_[k] = state.sliding[k] && (along_friction >= 0.0 || speed_[k] <= 1e-12);
  }
  state.stick(may_stop_);
  for (int k = 0; k < n; ++k)
    if (state.sliding[k]) state.slip_directions.row(k) = -slip.row(k) / speed_[k];
}

void RigidIntegrator::advance(const ModelTerms& terms, const ContactState& state, double h) {
  const Vector& q = terms.q;
  const Vector& v = terms.v;
  if (scheme_ == Scheme::euler) {
    dv_ = v * h;
    q_new_ = integrate(robot_, q, dv_);
    v_new_ = v + h * dynamics_.a;
    return;
  }
  v_new_ = v + h * dynamics_.a;
  // Targets (anchor - p) / h; the rows of free feet (NaN anchors) are not used, and of a sliding
  // foot only the normal component.
  target_ = (state.anchors - terms.foot_positions) / h;
  const FootMatrix* normals = ground_normals(*ground_, terms.foot_positions, normals_);
  v_new_ =
      project_velocity(*dynamics_.system, v_new_, state.in_contact, target_, dynamics_mode_, &state.sliding, normals);
  dv_ = v_new_ * h;
  q_new_ = integrate(robot_, q, dv_);
}

const StepResult& RigidIntegrator::step(const ModelTerms& input, const Vector& tau, ContactState& state_in, double dt,
                                        const Vector* external_force) {
  dt = check_time_step(dt);
  const int n = robot_.n_feet;
  applied_force(robot_.nv, tau, external_force, tau_);  // checked here once, not per sub-step
  check_contact_mask(n, state_in.in_contact);
  if (state_in.anchors.rows() != n || state_in.slip_directions.rows() != n ||
      static_cast<int>(state_in.sliding.size()) != n)
    throw InvalidInputError("contact state must hold " + std::to_string(n) + " feet");
  ContactState& state = result_.state;
  if (&state != &state_in) state = state_in;
  StepResult& result = result_;
  result.forces.setZero(n, 3);
  result.impulses.setZero(n, 3);
  result.touchdowns.assign(n, false);
  result.liftoffs.assign(n, false);
  result.slips.assign(n, false);
  const ModelTerms* terms = &input;
  // The input may be result_.terms itself: the first new terms go to the spare buffer.
  update_sliding(*terms, state);
  bool has_due = false;  // feet located to reach the ground at the start of the next sub-step
  double remaining = dt;
  int substep = 0;
  bool done = false;
  for (; substep < max_substeps_; ++substep) {
    if (locate_touchdown_ || substep == 0) {
      was_sliding_ = state.sliding;
      if (touchdown(terms, state, has_due ? &due_ : nullptr)) {
        or_into(result.touchdowns, touched_);
        or_into(result.liftoffs, released_);
        result.impulses += impact_.impulses;
        for (int k = 0; k < n; ++k) result.slips[k] = result.slips[k] || (state.sliding[k] && !was_sliding_[k]);
      }
    }
    has_due = false;
    if (remaining <= 1e-12 * dt) {
      done = true;
      break;
    }
    const FootMatrix* normals = ground_normals(*ground_, terms->foot_positions, normals_);
    solve_contact_dynamics(system_, *terms, tau_, state.in_contact, dynamics_mode_, true, normals, friction_,
                           &state.sliding, &state.slip_directions, dynamics_);
    if (any(dynamics_.released)) {
      state.lift(dynamics_.released);
      or_into(result.liftoffs, dynamics_.released);
    }
    if (dynamics_.has_friction) {
      state.set_sliding(dynamics_.sliding, dynamics_.slip_directions);
      or_into(result.slips, dynamics_.slipped);
    }
    double h = remaining;
    if (locate_touchdown_) {
      free_.resize(n);
      for (int k = 0; k < n; ++k) free_[k] = !state.in_contact[k];
      has_due = locate_touchdown(*terms, dynamics_.cartesian_acceleration, free_, remaining, *ground_, scheme_,
                                 contact_tolerance_, h, due_, touchdown_workspace_);
    }
    advance(*terms, state, h);
    result.forces += h * dynamics_.forces;
    remaining -= h;
    ModelTerms& next = other_terms(terms);
    stickinsect::compute_terms(robot_, data_, q_new_, v_new_, next);
    terms = &next;
    if (remaining <= 1e-12 * dt && !has_due) {
      done = true;
      break;
    }
  }
  if (!done)
    throw SolverError("step of " + python_repr(dt) + " s needed more than " + std::to_string(max_substeps_) +
                      " sub-steps");
  if (terms != &result.terms) std::swap(result.terms, spare_terms_);
  result.q = result.terms.q;
  result.v = result.terms.v;
  result.forces /= dt;
  result.substeps = substep + 1;
  state_in = state;
  return result;
}

}  // namespace stickinsect
