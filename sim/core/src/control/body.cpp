// The body controller's desired wrench (control/body.py); see control/body.hpp.
#include "control/body.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"
#include "control/forces/wrench.hpp"

namespace stickinsect {

void BodyGains::validate() const {
  const std::pair<const char*, double> values[] = {{"kp_height", kp_height},     {"kd_height", kd_height},
                                                   {"ki_height", ki_height},     {"kp_attitude", kp_attitude},
                                                   {"kd_attitude", kd_attitude}, {"integral_limit", integral_limit}};
  for (const auto& [name, value] : values) {
    if (!(value >= 0.0 && !std::isnan(value))) {
      throw InvalidInputError(std::string(name) + " must be >= 0, got " + python_repr(value));
    }
  }
}

Feedforward feedforward_from_string(const std::string& feedforward) {
  if (feedforward == "model") return Feedforward::model;
  if (feedforward == "thesis") return Feedforward::thesis;
  throw InvalidInputError("feedforward must be one of ('model', 'thesis'), got '" + feedforward + "'");
}

MassMode mass_mode_from_string(const std::string& mass) {
  if (mass == "total") return MassMode::total;
  if (mass == "body") return MassMode::body;
  throw InvalidInputError("mass must be one of ('total', 'body'), got '" + mass + "'");
}

InertiaMode inertia_mode_from_string(const std::string& inertia) {
  if (inertia == "composite") return InertiaMode::composite;
  if (inertia == "body") return InertiaMode::body;
  throw InvalidInputError("inertia must be one of ('composite', 'body'), got '" + inertia + "'");
}

Vector3 zyx_euler_rates(const Vector3& angles, const Vector3& angular_velocity_body) {
  const double pitch = angles[1], roll = angles[2];
  const double wx = angular_velocity_body[0], wy = angular_velocity_body[1], wz = angular_velocity_body[2];
  const double cos_pitch = std::cos(pitch);
  if (std::abs(cos_pitch) < 1e-9) {
    throw InvalidInputError("ZYX Euler rates are singular at pitch " + python_repr(pitch) + " rad (+-pi/2)");
  }
  const double sin_roll = std::sin(roll), cos_roll = std::cos(roll);
  const double yaw_rate = (sin_roll * wy + cos_roll * wz) / cos_pitch;
  const double pitch_rate = cos_roll * wy - sin_roll * wz;
  const double roll_rate = wx + std::sin(pitch) * yaw_rate;
  return {yaw_rate, pitch_rate, roll_rate};
}

BodyController::BodyController(double body_height_, double body_mass_, double total_mass_, const Matrix3& body_inertia_,
                               double gravity_, const BodyGains& gains_, Feedforward feedforward_, MassMode mass_,
                               InertiaMode inertia_)
    : body_height(body_height_),
      body_mass(body_mass_),
      total_mass(total_mass_),
      body_inertia(body_inertia_),
      gravity(gravity_),
      gains(gains_),
      feedforward(feedforward_),
      mass_mode(mass_),
      inertia_mode(inertia_) {
  gains.validate();
}

BodyController::BodyController(double body_height_, double body_mass_, double total_mass_, const Matrix3& body_inertia_,
                               double gravity_, const BodyGains& gains_, const std::string& feedforward_,
                               const std::string& mass_, const std::string& inertia_)
    : BodyController(body_height_, body_mass_, total_mass_, body_inertia_, gravity_, gains_,
                     feedforward_from_string(feedforward_), mass_mode_from_string(mass_),
                     inertia_mode_from_string(inertia_)) {}

Vector6 BodyController::wrench(const ModelTerms& terms, double dt, double ground_height) {
  // The reference's scalar arithmetic, operation for operation (bitwise equal results).
  const BodyGains& k = gains;
  const Matrix3& R = terms.body_rotation;  // ^I R_B
  const double r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2);
  const double r10 = R(1, 0), r11 = R(1, 1), r12 = R(1, 2);
  const double r20 = R(2, 0), r21 = R(2, 1), r22 = R(2, 2);
  const double vx = terms.v[0], vy = terms.v[1], vz = terms.v[2];
  const Vector3 omega(terms.v[3], terms.v[4], terms.v[5]);
  const double height_error = body_height + ground_height - terms.body_position[2];
  const double height_rate = r20 * vx + r21 * vy + r22 * vz;  // q3' = (R v_lin)_z
  const Vector3 angles = zyx_euler_angles(R);                 // (q4, q5, q6) of (A.1)
  const double yaw = angles[0], pitch = angles[1], roll = angles[2];
  const Vector3 rates = zyx_euler_rates(angles, omega);
  const double yaw_rate = rates[0], pitch_rate = rates[1], roll_rate = rates[2];
  const double vertical = k.kp_height * height_error - k.kd_height * height_rate + k.ki_height * height_integral;
  // alpha in inertial axes: roll about x, pitch about y, yaw about z (4.10).
  const double kp = -k.kp_attitude, kd = k.kd_attitude;
  const double a0 = kp * roll - kd * roll_rate;
  const double a1 = kp * pitch - kd * pitch_rate;
  const double a2 = kp * yaw - kd * yaw_rate;
  // ^B R_I alpha = R^T alpha
  const double b0 = r00 * a0 + r10 * a1 + r20 * a2;
  const double b1 = r01 * a0 + r11 * a1 + r21 * a2;
  const double b2 = r02 * a0 + r12 * a1 + r22 * a2;
  const Matrix3 inertia = inertia_mode == InertiaMode::composite ? Matrix3(terms.M.block<3, 3>(3, 3)) : body_inertia;
  // ^B R_I [0, 0, a] = a * (row 2 of ^I R_B).
  const double m = mass();
  const double f = m * vertical;
  Vector6 out;
  out[0] = f * r20;
  out[1] = f * r21;
  out[2] = f * r22;
  out[3] = inertia(0, 0) * b0 + inertia(0, 1) * b1 + inertia(0, 2) * b2;
  out[4] = inertia(1, 0) * b0 + inertia(1, 1) * b1 + inertia(1, 2) * b2;
  out[5] = inertia(2, 0) * b0 + inertia(2, 1) * b1 + inertia(2, 2) * b2;
  if (feedforward == Feedforward::model) {
    for (int i = 0; i < 6; ++i) out[i] = out[i] + terms.gravity[i];
  } else {
    const double weight = m * gravity;
    out[0] += weight * r20;
    out[1] += weight * r21;
    out[2] += weight * r22;
  }
  if (dt != 0.0) {
    const double limit = k.integral_limit;
    height_integral = std::min(limit, std::max(-limit, height_integral + height_error * dt));
  }
  return out;
}

}  // namespace stickinsect
