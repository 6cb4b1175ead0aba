// Python twin: sim/physics/state.py.
// What the rigid contact model carries from one step to the next (sim/physics/state.py's
// ContactState) and what a step returns (StepResult); positions and forces in the inertial frame.
#pragma once

#include "insect/robot.hpp"
#include "sim/physics/ground.hpp"

namespace stickinsect {

/// Which feet are on the ground and where they were put down.
struct ContactState {
  Mask in_contact;             ///< N
  FootMatrix anchors;          ///< N x 3, the ground point of each grounded foot (NaN rows for free feet)
  Mask sliding;                ///< N, grounded feet that slide (finite friction)
  FootMatrix slip_directions;  ///< N x 3, unit direction of the friction force on sliding feet (zero rows otherwise)

  ContactState() = default;
  /// ``sliding`` all false and ``slip_directions`` zero (Python's defaults).
  ContactState(const Mask& in_contact, const FootMatrix& anchors);
  ContactState(const Mask& in_contact, const FootMatrix& anchors, const Mask& sliding,
               const FootMatrix& slip_directions);

  int n_feet() const { return static_cast<int>(in_contact.size()); }
  /// No foot on the ground.
  static ContactState airborne(int n_feet);
  /// Feet within ``tolerance`` (m) of the ground are grounded, anchored below themselves.
  static ContactState from_feet(const FootMatrix& foot_positions, const Terrain& ground, double tolerance = 1e-6);

  /// Ground ``feet`` at the rows of ``points`` (rows of other feet ignored), sticking.
  void put_down(const Mask& feet, const FootMatrix& points);
  /// Free ``feet``.
  void lift(const Mask& feet);
  /// ``feet`` no longer slide.
  void stick(const Mask& feet);
  /// The sliding set and friction directions a contact solve returned (masked by in_contact).
  void set_sliding(const Mask& sliding, const FootMatrix& directions);
};

/// The state after one step and what happened during it (state.py's StepResult).
struct StepResult {
  Vector q, v;                ///< at the end of the step (= terms.q, terms.v)
  ContactState state;         ///< at the end of the step
  FootMatrix forces;          ///< N x 3, the ground's force on each foot, mean over the step (impulses excluded)
  FootMatrix impulses;        ///< N x 3, impact impulses applied during the step (N s)
  Mask touchdowns, liftoffs;  ///< feet that touched down / lifted off during the step
  Mask slips;                 ///< feet that started to slide during the step
  int substeps = 0;           ///< dynamics evaluations (1 unless a touchdown split the step)
  ModelTerms terms;           ///< compute_terms(q, v) at the end of the step
};

}  // namespace stickinsect
