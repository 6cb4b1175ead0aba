// Python twin: control/body.py.
// The body controller's desired wrench (thesis eqs. 4.8-4.10), in body coordinates. Mirrors
// control/body.py (BodyGains, BodyController); the names are the Python ones.
//
//   f^B   = ^B R_I m [0, 0, g + K_p (H_B - q3) - K_d q3' + K_i int (H_B - q3) dt]    (4.9)
//   tau^B = I_c ^B R_I [-K_p q6 - K_d q6', -K_p q5 - K_d q5', -K_p q4 - K_d q4']      (4.10)
//
// with q4 yaw, q5 pitch, q6 roll the ZYX Euler angles of (A.1). The integral is of the height
// error (SPEC: (4.9)'s -K_i int q3 dt is a typo). Modes (docs/control.md): feedforward "model"
// (the body rows of G(q), default) or "thesis" (^B R_I m [0, 0, g], no torque); mass "total"
// (default) or "body"; inertia "composite" (M[3:6, 3:6], default) or "body" (the body's own).
#pragma once

#include <string>

#include "control/forces/interface.hpp"
#include "insect/robot.hpp"

namespace stickinsect {

/// Gains of (4.9, 4.10) (control.body.BodyGains; same defaults). validate() throws
/// InvalidInputError with the reference's message for a negative or NaN gain.
struct BodyGains {
  double kp_height = 400.0;        ///< K_p (1/s^2) of the height PID (4.9)
  double kd_height = 40.0;         ///< K_d (1/s)
  double ki_height = 2000.0;       ///< K_i (1/s^3)
  double kp_attitude = 400.0;      ///< K_p (1/s^2) of the attitude PD (4.10)
  double kd_attitude = 40.0;       ///< K_d (1/s)
  double integral_limit = 2.5e-3;  ///< bound (m s) on the height-error integral; inf for none
  void validate() const;
};

enum class Feedforward { model, thesis };
enum class MassMode { total, body };
enum class InertiaMode { composite, body };
/// The reference's mode strings; throw InvalidInputError with its messages otherwise.
Feedforward feedforward_from_string(const std::string& feedforward);
/// The mass and inertia modes likewise: "total"/"body", "composite"/"body".
MassMode mass_mode_from_string(const std::string& mass);
InertiaMode inertia_mode_from_string(const std::string& inertia);

/// Rates (yaw', pitch', roll') of the ZYX angles from the body-frame angular velocity
/// (insect.robot.zyx_euler_rates, inverting A.1's omega_B). Throws InvalidInputError at pitch +-90 deg.
Vector3 zyx_euler_rates(const Vector3& angles, const Vector3& angular_velocity_body);

/// The desired body wrench (4.9, 4.10) with the height integral as its state.
class BodyController {
 public:
  /// body_height: H_B (m, the desired q3 of 4.8); body_mass, total_mass: m_B and the whole
  /// insect's (kg); body_inertia: the body's own rotational inertia about its CoM, body axes;
  /// gravity: g (m/s^2). Validates the gains.
  BodyController(double body_height, double body_mass, double total_mass, const Matrix3& body_inertia, double gravity,
                 const BodyGains& gains = BodyGains(), Feedforward feedforward = Feedforward::model,
                 MassMode mass = MassMode::total, InertiaMode inertia = InertiaMode::composite);
  /// The same with the reference's mode strings ("model"/"thesis", "total"/"body", "composite"/"body").
  BodyController(double body_height, double body_mass, double total_mass, const Matrix3& body_inertia, double gravity,
                 const BodyGains& gains, const std::string& feedforward, const std::string& mass,
                 const std::string& inertia);

  /// The desired wrench (f^B, tau^B) on the body, body coordinates (4.9, 4.10). Uses the height
  /// integral so far, then adds (H_B + ground_height - q3) dt to it, clipped to +-integral_limit
  /// (dt = 0 leaves the state). ground_height: the level the body height is measured from.
  /// Reads terms.v[0:6], body_rotation, body_position, M (composite inertia) and gravity ("model").
  Vector6 wrench(const ModelTerms& terms, double dt = 0.0, double ground_height = 0.0);

  /// Zero the height-error integral.
  void reset() { height_integral = 0.0; }
  /// The m of (4.9) in use.
  double mass() const { return mass_mode == MassMode::total ? total_mass : body_mass; }

  double body_height, body_mass, total_mass;
  Matrix3 body_inertia;
  double gravity;
  BodyGains gains;
  Feedforward feedforward;
  MassMode mass_mode;
  InertiaMode inertia_mode;
  double height_integral = 0.0;  ///< int (H_B - q3) dt (m s), the controller's state
};

}  // namespace stickinsect
