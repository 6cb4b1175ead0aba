// ContactState (sim/physics/state.py): the same updates of the contact bookkeeping.
#include "sim/physics/state.hpp"

#include <cmath>
#include <limits>

namespace stickinsect {

ContactState::ContactState(const Mask& in_contact_, const FootMatrix& anchors_)
    : in_contact(in_contact_),
      anchors(anchors_),
      sliding(in_contact_.size(), false),
      slip_directions(FootMatrix::Zero(static_cast<Eigen::Index>(in_contact_.size()), 3)) {}

ContactState::ContactState(const Mask& in_contact_, const FootMatrix& anchors_, const Mask& sliding_,
                           const FootMatrix& slip_directions_)
    : in_contact(in_contact_), anchors(anchors_), sliding(sliding_), slip_directions(slip_directions_) {}

ContactState ContactState::airborne(int n_feet) {
  return ContactState(Mask(n_feet, false), FootMatrix::Constant(n_feet, 3, std::numeric_limits<double>::quiet_NaN()));
}

ContactState ContactState::from_feet(const FootMatrix& foot_positions, const Terrain& ground, double tolerance) {
  const int n = static_cast<int>(foot_positions.rows());
  const Vector clearance = ground.clearances(foot_positions);
  const FootMatrix surface = ground.surface_points(foot_positions);
  ContactState state = airborne(n);
  for (int k = 0; k < n; ++k)
    if (std::abs(clearance[k]) <= tolerance) {
      state.in_contact[k] = true;
      state.anchors.row(k) = surface.row(k);
    }
  return state;
}

void ContactState::put_down(const Mask& feet, const FootMatrix& points) {
  for (size_t k = 0; k < feet.size(); ++k)
    if (feet[k]) {
      in_contact[k] = true;
      anchors.row(k) = points.row(k);
    }
  stick(feet);
}

void ContactState::lift(const Mask& feet) {
  for (size_t k = 0; k < feet.size(); ++k)
    if (feet[k]) {
      in_contact[k] = false;
      anchors.row(k).setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  stick(feet);
}

void ContactState::stick(const Mask& feet) {
  for (size_t k = 0; k < feet.size(); ++k)
    if (feet[k]) {
      sliding[k] = false;
      slip_directions.row(k).setZero();
    }
}

void ContactState::set_sliding(const Mask& sliding_, const FootMatrix& directions) {
  for (size_t k = 0; k < sliding.size(); ++k) {
    sliding[k] = sliding_[k] && in_contact[k];
    if (sliding[k])
      slip_directions.row(k) = directions.row(k);
    else
      slip_directions.row(k).setZero();
  }
}

}  // namespace stickinsect
