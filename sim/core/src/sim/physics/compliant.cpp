// CompliantIntegrator (sim/physics/compliant.py): the same spring-damper forces, the same
// release/slip loop and anchor updates, in the same order.
#include "sim/physics/compliant.hpp"

#include "common/errors.hpp"
#include "common/python_text.hpp"
#include "sim/physics/applied_force.hpp"
#include "sim/physics/friction.hpp"
#include "sim/physics/inputs.hpp"
#include "sim/physics/plane_terrain.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace stickinsect {

namespace {

std::optional<double> none_if_nan(std::optional<double> value) {
  if (value && std::isnan(*value)) return std::nullopt;
  return value;
}

/// CompliantContact.__post_init__'s check of one parameter.
double checked_parameter(const char* name, double value) {
  if (!(std::isfinite(value) && value >= 0.0))
    throw InvalidInputError(std::string("compliant contact ") + name + " must be finite and >= 0, got " +
                            python_repr(value));
  return value;
}

double checked_stiffness(double stiffness, double damping, std::optional<double> k_t, std::optional<double> c_t) {
  checked_parameter("stiffness", stiffness);
  checked_parameter("damping", damping);
  if (k_t) checked_parameter("tangential_stiffness", *k_t);
  if (c_t) checked_parameter("tangential_damping", *c_t);
  if (stiffness <= 0.0)
    throw InvalidInputError("compliant contact stiffness must be positive, got " + python_repr(stiffness));
  return stiffness;
}

}  // namespace

CompliantIntegrator::CompliantIntegrator(const Robot& robot, double stiffness, double damping,
                                         std::optional<double> tangential_stiffness,
                                         std::optional<double> tangential_damping, std::optional<double> friction,
                                         std::shared_ptr<const Terrain> terrain)
    : robot_(robot),
      stiffness_(
          checked_stiffness(stiffness, damping, none_if_nan(tangential_stiffness), none_if_nan(tangential_damping))),
      damping_(damping),
      k_t_(none_if_nan(tangential_stiffness).value_or(stiffness)),
      c_t_(none_if_nan(tangential_damping).value_or(damping)),
      friction_(check_friction(none_if_nan(friction))),
      ground_(terrain ? std::move(terrain) : std::make_shared<FlatGround>()),
      max_iterations_(2 * robot.n_feet + 2),
      data_(robot),
      lu_(robot.nv) {
  const int n = robot.n_feet;
  const int nv = robot.nv;
  system_.resize(nv, nv);
  sum_.resize(nv, nv);
  gains_jacobian_.resize(3, nv);
  generalized_.resize(nv);
  momentum_.resize(nv);
  rhs_.resize(nv);
  v_new_.resize(nv);
  dv_.resize(nv);
  depth_.resize(n);
  normal_.resize(n);
  anchors_.resize(n, 3);
  elastic_.resize(n, 3);
  slide_force_.resize(n, 3);
  forces_.resize(n, 3);
  gains_.assign(n, Matrix3::Zero());
  pressing_.assign(n, false);
  sliding_.assign(n, false);
}

void CompliantIntegrator::check_config(const std::string& dynamics) {
  if (dynamics != "exact")
    throw InvalidInputError("contact_model 'compliant' has its own dynamics; it needs dynamics 'exact'");
}

void CompliantIntegrator::compute_terms(const Vector& q, const Vector& v, ModelTerms& terms) {
  stickinsect::compute_terms(robot_, data_, q, v, terms);
}

ContactState CompliantIntegrator::initial_state(const ModelTerms& terms, double tolerance) const {
  return ContactState::from_feet(terms.foot_positions, *ground_, tolerance);
}

void CompliantIntegrator::forces(const FootMatrix& feet, double h) {
  const int n = robot_.n_feet;
  const double normal_gain = h * stiffness_ + damping_;
  for (int k = 0; k < n; ++k) {
    if (!pressing_[k]) {
      elastic_.row(k).setZero();
      gains_[k].setZero();
      continue;
    }
    const Vector3 normal = normals_.row(k).transpose();
    const Matrix3 n_outer = normal * normal.transpose();
    const Matrix3 tangent = Matrix3::Identity() - n_outer;
    const double k_t = sliding_[k] ? 0.0 : k_t_;
    const double c_t = sliding_[k] ? 0.0 : c_t_;
    gains_[k] = normal_gain * n_outer + (h * k_t + c_t) * tangent;
    const double spring = stiffness_ * depth_[k];
    for (int i = 0; i < 3; ++i) elastic_(k, i) = spring * normal[i];
    if (sliding_[k]) {
      elastic_.row(k) += slide_force_.row(k);
    } else {
      const double o0 = feet(k, 0) - anchors_(k, 0), o1 = feet(k, 1) - anchors_(k, 1), o2 = feet(k, 2) - anchors_(k, 2);
      for (int i = 0; i < 3; ++i)
        elastic_(k, i) -= k_t_ * numpy_row_dot(tangent(i, 0), tangent(i, 1), tangent(i, 2), o0, o1, o2);
    }
  }
}

const StepResult& CompliantIntegrator::step(const ModelTerms& terms, const Vector& tau, ContactState& state_in,
                                            double dt, const Vector* external_force) {
  const double h = check_time_step(dt);
  const int n = robot_.n_feet;
  applied_force(robot_.nv, tau, external_force, tau_);
  check_contact_mask(n, state_in.in_contact);
  if (state_in.anchors.rows() != n || state_in.slip_directions.rows() != n ||
      static_cast<int>(state_in.sliding.size()) != n)
    throw InvalidInputError("contact state must hold " + std::to_string(n) + " feet");
  before_in_contact_ = state_in.in_contact;
  before_sliding_ = state_in.sliding;
  const FootMatrix& feet = terms.foot_positions;
  ground_->normals(feet, normals_);
  ground_->clearances(feet, clearance_);
  for (int k = 0; k < n; ++k) depth_[k] = -clearance_[k] * normals_(k, 2);
  // A foot that has just sunk in is anchored where it entered the ground.
  ground_->surface_points(feet, surface_);
  anchors_ = state_in.anchors;
  for (int k = 0; k < n; ++k) {
    pressing_[k] = depth_[k] > 0.0;
    if (pressing_[k] && !before_in_contact_[k]) anchors_.row(k) = surface_.row(k);
    // Every foot is first tried sticking: a foot that slid has its anchor on the cone's edge,
    // so it sticks again as soon as it asks for less than mu f_n.
    sliding_[k] = false;
  }
  slide_force_.setZero();
  const Matrix& J = terms.foot_jacobians;
  generalized_ = h * (tau_ - terms.nonlinear_effects);
  momentum_.noalias() = terms.M * terms.v;
  bool settled = false;
  for (int iteration = 0; iteration < max_iterations_; ++iteration) {
    forces(feet, h);
    sum_.setZero();
    rhs_.setZero();
    for (int k = 0; k < n; ++k) {
      if (!pressing_[k]) continue;  // zero gains and force: no contribution
      const auto J_k = J.middleRows(3 * k, 3);
      gains_jacobian_.noalias() = gains_[k] * J_k;
      sum_.noalias() += J_k.transpose() * gains_jacobian_;
      rhs_.noalias() += J_k.transpose() * elastic_.row(k).transpose();
    }
    system_ = terms.M + h * sum_;
    rhs_ = momentum_ + generalized_ + h * rhs_;
    lu_.compute(system_);
    const Matrix& factors = lu_.matrixLU();
    for (Eigen::Index i = 0; i < factors.rows(); ++i)
      if (factors(i, i) == 0.0) throw SolverError("compliant contact step is singular: Singular matrix");
    v_new_ = lu_.solve(rhs_);
    bool pulling = false;
    for (int k = 0; k < n; ++k) {
      if (!pressing_[k]) {
        forces_.row(k) = elastic_.row(k);  // zero
        normal_[k] = 0.0;
        continue;
      }
      const auto J_k = J.middleRows(3 * k, 3);
      const Vector3 velocity = J_k * v_new_;
      forces_.row(k) = elastic_.row(k) - (gains_[k] * velocity).transpose();
      normal_[k] = einsum_dot(forces_, normals_, k);
      pulling |= normal_[k] < 0.0;
    }
    if (pulling) {  // the ground does not pull: that foot is released
      for (int k = 0; k < n; ++k) {
        if (pressing_[k] && normal_[k] < 0.0) pressing_[k] = false;
        sliding_[k] = sliding_[k] && pressing_[k];
      }
      continue;
    }
    if (!friction_) {
      settled = true;
      break;
    }
    const double mu = *friction_;
    bool leaving = false;
    for (int k = 0; k < n; ++k) {
      if (!pressing_[k] || sliding_[k]) continue;
      const double along = einsum_dot(forces_, normals_, k);
      const Vector3 tangential(forces_(k, 0) - along * normals_(k, 0), forces_(k, 1) - along * normals_(k, 1),
                               forces_(k, 2) - along * normals_(k, 2));
      const double magnitude =
          std::sqrt((tangential[0] * tangential[0] + tangential[1] * tangential[1]) + tangential[2] * tangential[2]);
      if (magnitude > mu * normal_[k] * (1.0 + 1e-9) + 1e-15) {
        leaving = true;
        sliding_[k] = true;
        slide_force_.row(k) = ((mu * normal_[k] / magnitude) * tangential).transpose();
      }
    }
    if (!leaving) {
      settled = true;
      break;
    }
  }
  if (!settled)
    throw SolverError("compliant contact set did not settle in " + std::to_string(max_iterations_) + " iterations");
  dv_ = v_new_ * h;
  q_new_ = integrate(robot_, terms.q, dv_);
  // The input may be result_.terms itself: the new terms go to the spare buffer, then swap.
  ModelTerms& next = &terms == &result_.terms ? spare_terms_ : result_.terms;
  stickinsect::compute_terms(robot_, data_, q_new_, v_new_, next);
  if (&next != &result_.terms) std::swap(result_.terms, spare_terms_);
  const ModelTerms& new_terms = result_.terms;
  StepResult& result = result_;
  ContactState& state = result.state;
  // Sliding feet drag their anchors: the spring stays on the cone's edge.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  state.slip_directions.setZero(n, 3);
  for (int k = 0; k < n; ++k) {
    if (friction_ && sliding_[k]) {
      for (int i = 0; i < 3; ++i)
        anchors_(k, i) = new_terms.foot_positions(k, i) + (k_t_ > 0.0 ? slide_force_(k, i) / k_t_ : 0.0);
    }
    if (!pressing_[k]) anchors_.row(k).setConstant(nan);
    if (sliding_[k]) {
      const double norm = row_norm(slide_force_, k);
      if (norm > 0.0) state.slip_directions.row(k) = slide_force_.row(k) / norm;
    }
    if (!pressing_[k]) forces_.row(k).setZero();
  }
  state.in_contact = pressing_;
  state.anchors = anchors_;
  state.sliding = sliding_;
  result.q = new_terms.q;
  result.v = new_terms.v;
  result.forces = forces_;
  result.impulses.setZero(n, 3);
  result.touchdowns.resize(n);
  result.liftoffs.resize(n);
  result.slips.resize(n);
  for (int k = 0; k < n; ++k) {
    result.touchdowns[k] = pressing_[k] && !before_in_contact_[k];
    result.liftoffs[k] = before_in_contact_[k] && !pressing_[k];
    result.slips[k] = sliding_[k] && !before_sliding_[k];
  }
  result.substeps = 1;
  state_in = state;
  return result;
}

}  // namespace stickinsect
