// Python twin: control/stability.py.
// Static stability (control/stability.py): the support polygon and the centre of mass's margin
// inside it (McGhee and Frank 1968), and the controller's support rule that uses it
// (control/controller.py, WalkingController._support).
//
//   s(c, P) = + dist(c, boundary P)  if c lies in P,   - dist(c, P)  if it does not;
//
// two (or collinear) feet give -dist(c, segment), one foot -|c - p|, none -inf.
#pragma once

#include <Eigen/Core>

#include <string>

#include "insect/robot.hpp"

namespace stickinsect {

using PlanePoints = Eigen::Matrix<double, Eigen::Dynamic, 2>;

/// The convex hull of points in the plane, counter-clockwise from the smallest (x, y)
/// (Andrew's monotone chain, strict left turns only; support_polygon). K = 0 for no points,
/// 1 when all coincide, 2 when collinear (the extreme points), else the corners.
/// Throws NonFiniteError for NaN or infinity (the reference's message).
PlanePoints support_polygon(const Eigen::Ref<const PlanePoints>& points_xy);

/// The static stability margin s(c, P) (m) of com over the hull of feet (K x 2, K may be 0).
/// Throws NonFiniteError for non-finite com or feet.
double stability_margin(const Eigen::Vector2d& com, const Eigen::Matrix<double, -1, 2>& feet);

/// ControllerConfig.support_legs: which feet carry the body.
enum class SupportRule { stance, contact, stable };
/// "stance", "contact" or "stable"; throws InvalidInputError otherwise.
SupportRule support_rule_from_string(const std::string& rule);

/// WalkingController._support: "contact": in_contact; "stance": in_contact & in_stance;
/// "stable": in_contact & in_stance, unless feet still down after their swing began exist and
/// the stance feet's polygon leaves the centre of mass (terms.centre_of_mass, inertial x, y)
/// less than support_margin (m) inside it, then in_contact. Feet: terms.foot_positions.
Mask support_legs(SupportRule rule, const ModelTerms& terms, const Mask& in_contact, const Mask& in_stance,
                  double support_margin);

}  // namespace stickinsect
