// Python twin: sim/physics/contact_model.py.
// The contact-model interface of the core (sim/physics/contact_model.py's ContactModel): what
// the walk needs from a model of the feet on the ground. "rigid" (sim/physics/rigid_integrator.hpp) and
// "compliant" (sim/physics/compliant.hpp) implement it.
#pragma once

#include "insect/robot.hpp"
#include "sim/physics/state.hpp"

namespace stickinsect {

/// A model of the feet on the ground that steps the robot (ContactModel): rigid or compliant.
class ContactModel {
 public:
  virtual ~ContactModel() = default;
  /// Advance by dt from ``terms`` (= compute_terms(q, v) at the start) with tau (+ the optional
  /// external_force, nv) held constant; ``state`` becomes the end state. Returns the model's own
  /// result buffer, valid until the next step (``terms`` may be the previous result's terms).
  virtual const StepResult& step(const ModelTerms& terms, const Vector& tau, ContactState& state, double dt,
                                 const Vector* external_force = nullptr) = 0;
  /// compute_terms(q, v) with the model's own pinocchio::Data.
  virtual void compute_terms(const Vector& q, const Vector& v, ModelTerms& terms) = 0;
};

}  // namespace stickinsect
