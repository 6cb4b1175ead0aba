// Python twin: control/legs.py.
// The leg controller: PD plus gravity at the foot (thesis 4.2-4.4). Mirrors
// control/legs.py's LegController (the reference) and how control/controller.py's
// WalkingController.step feeds it (xdot_i = J_l_i qdot_i).
#pragma once

#include <Eigen/Core>

#include "common/types.hpp"

#include <string>
#include <vector>

namespace stickinsect {

/// Which legs get G_l (legs.GRAVITY_COMPENSATION_MODES): every leg, feet not in contact,
/// or legs in the pattern generator's swing phase (the thesis's wording, 4.3).
enum class GravityCompensation { always, air, swing };

/// PD plus gravity control of every foot (4.2-4.4), in body coordinates:
///   F_i = m_eff [K_p (x_d_i - x_i) + K_d (xdot_d_i - xdot_i)]            (4.2)
///   tau_l_i = J_l_i^T F_i (+ G_l_i where gravity is compensated)          (4.3)
///   m_eff = m_leg in the air, m_body / 4 on the ground                     (4.4)
class LegController {
 public:
  /// LegController(kp, kd, leg_mass, body_mass, gravity_compensation) with the reference's
  /// checks and messages: each number finite and >= 0, the mode one of "always", "air", "swing".
  LegController(double kp, double kd, double leg_mass, double body_mass,
                const std::string& gravity_compensation = "always");

  /// tau_l (N x 3, resized if needed) of (4.3) for every leg (LegController.torques).
  /// desired, desired_velocity: x_d, xdot_d of the foot path (4.1); actual, actual_velocity:
  /// x, xdot = J_l qdot_leg, all body coordinates; leg_jacobians_body: J_l per leg;
  /// gravity_legs: G_l, the legs' rows of the generalized gravity; in_contact chooses m_eff
  /// (4.4); in_stance: legs in the generator's stance phase (theta < 1).
  void torques(const FootMatrix& desired, const FootMatrix& desired_velocity, const FootMatrix& actual,
               const FootMatrix& actual_velocity, const std::vector<Matrix3>& leg_jacobians_body,
               const FootMatrix& gravity_legs, const Mask& in_contact, const Mask& in_stance,
               FootMatrix& torques) const;

  /// m_eff of (4.4) (legs.effective_masses for one leg).
  double effective_mass(bool in_contact) const { return in_contact ? 0.25 * body_mass : leg_mass; }
  /// Whether a leg gets G_l (LegController.compensated for one leg).
  bool compensated(bool in_contact, bool in_stance) const;
  /// The mode's name, "always", "air" or "swing".
  std::string gravity_compensation_name() const;

  /// xdot_i = J_l_i qdot_i (N x 3): each foot's velocity relative to the body, body axes
  /// (legs.foot_velocities_body; WalkingController.step's feet_velocity). leg_rates: N x 3.
  static void foot_velocities_body(const std::vector<Matrix3>& leg_jacobians_body, const FootMatrix& leg_rates,
                                   FootMatrix& velocities);

  double kp;         ///< K_p (1/s^2)
  double kd;         ///< K_d (1/s)
  double leg_mass;   ///< m_leg (kg)
  double body_mass;  ///< m_body (kg)
  GravityCompensation gravity_compensation;
};

}  // namespace stickinsect
