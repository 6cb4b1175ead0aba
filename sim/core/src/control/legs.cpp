// The leg controller (thesis 4.2-4.4): see control/legs.hpp.
#include "control/legs.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "common/python_text.hpp"

namespace stickinsect {

LegController::LegController(double kp_, double kd_, double leg_mass_, double body_mass_,
                             const std::string& gravity_compensation_) {
  const std::pair<const char*, double> numbers[] = {
      {"kp", kp_}, {"kd", kd_}, {"leg_mass", leg_mass_}, {"body_mass", body_mass_}};
  for (const auto& [name, value] : numbers) {
    if (!(std::isfinite(value) && value >= 0.0))
      throw InvalidInputError(std::string(name) + " must be a finite number >= 0, got " + python_repr(value));
  }
  if (gravity_compensation_ == "always")
    gravity_compensation = GravityCompensation::always;
  else if (gravity_compensation_ == "air")
    gravity_compensation = GravityCompensation::air;
  else if (gravity_compensation_ == "swing")
    gravity_compensation = GravityCompensation::swing;
  else
    throw InvalidInputError("gravity_compensation must be one of ('always', 'air', 'swing'), got " +
                            python_str(gravity_compensation_));
  kp = kp_;
  kd = kd_;
  leg_mass = leg_mass_;
  body_mass = body_mass_;
}

bool LegController::compensated(bool in_contact, bool in_stance) const {
  switch (gravity_compensation) {
    case GravityCompensation::always: return true;
    case GravityCompensation::air: return !in_contact;
    default: return !in_stance;
  }
}

std::string LegController::gravity_compensation_name() const {
  switch (gravity_compensation) {
    case GravityCompensation::always: return "always";
    case GravityCompensation::air: return "air";
    default: return "swing";
  }
}

void LegController::torques(const FootMatrix& desired, const FootMatrix& desired_velocity, const FootMatrix& actual,
                            const FootMatrix& actual_velocity, const std::vector<Matrix3>& leg_jacobians_body,
                            const FootMatrix& gravity_legs, const Mask& in_contact, const Mask& in_stance,
                            FootMatrix& torques) const {
  const auto n = desired.rows();
  torques.resize(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double mass = effective_mass(in_contact[k]);  // (4.4)
    Eigen::RowVector3d force;
    for (int c = 0; c < 3; ++c)  // (4.2)
      force[c] = mass * (kp * (desired(k, c) - actual(k, c)) + kd * (desired_velocity(k, c) - actual_velocity(k, c)));
    const Matrix3& J = leg_jacobians_body[k];
    const bool add_gravity = compensated(in_contact[k], in_stance[k]);
    for (int c = 0; c < 3; ++c) {
      const double tau = force[0] * J(0, c) + force[1] * J(1, c) + force[2] * J(2, c);  // J_l^T F (4.3)
      torques(k, c) = tau + (add_gravity ? gravity_legs(k, c) : 0.0);
    }
  }
}

void LegController::foot_velocities_body(const std::vector<Matrix3>& leg_jacobians_body, const FootMatrix& leg_rates,
                                         FootMatrix& velocities) {
  const auto n = leg_rates.rows();
  velocities.resize(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Matrix3& J = leg_jacobians_body[k];
    for (int r = 0; r < 3; ++r)
      velocities(k, r) = J(r, 0) * leg_rates(k, 0) + J(r, 1) * leg_rates(k, 1) + J(r, 2) * leg_rates(k, 2);
  }
}

}  // namespace stickinsect
