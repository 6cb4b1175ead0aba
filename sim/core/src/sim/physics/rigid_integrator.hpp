// Python twin: sim/physics/rigid_integrator.py.
// Time stepping of the non-smooth walking dynamics (thesis 3.4, future work 5.2.1): the "rigid"
// contact model (sim/physics/integrators.py's RigidIntegrator). One step advances (q, v) by dt
// with the torque held constant (zero-order hold) and owns the contact bookkeeping. Within a step:
//  1. Touchdown (3.2.1, step 1): a free foot at or below the ground and moving down, or one
//     located to reach the ground at this instant, gets the impact (3.8).
//  2. Contact dynamics (3.7, or the exact form) at the current contact set; feet the dynamics
//     release lift off.
//  3. Touchdown location: if a free foot would reach the ground before the step ends (the
//     scheme's own quadratic in time, sim/physics/touchdown.hpp), the step is split there, the impact applied
//     at that instant and the rest taken with the new contact set.
// Schemes: "euler" (3.4), q+ = q (+) dt v, v+ = v + dt vdot; "semi_implicit", v* = v + dt vdot
// projected so that each grounded foot's velocity is (anchor - p) / dt (impacts' project_velocity),
// q+ = q (+) dt v+. (+) is pinocchio::integrate.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/physics/cartesian.hpp"
#include "sim/physics/contact_model.hpp"
#include "sim/physics/ground.hpp"
#include "sim/physics/impacts.hpp"
#include "sim/physics/rigid.hpp"
#include "sim/physics/state.hpp"
#include "sim/physics/touchdown.hpp"

namespace stickinsect {

/// Deterministic stepper of the rigid-foot contact dynamics (integrators.RigidIntegrator).
/// Holds its pinocchio::Data, factorisations and buffers: not copyable, not thread-safe.
class RigidIntegrator : public ContactModel {
 public:
  /// robot: outlives the integrator. terrain: the ground (the reference's ``ground``; FlatGround
  /// at 0 if null). locate_touchdown: split steps at touchdown (false: a touchdown is noticed
  /// only at the start of the next step, as the thesis). contact_tolerance (m): a free foot within
  /// it of the ground and moving down touches down. friction: Coulomb mu (exact dynamics only),
  /// nullopt (or NaN) for none. leg_names: names in SingularJacobianError (empty: foot frames).
  /// Throws InvalidInputError as the reference's constructor.
  RigidIntegrator(const Robot& robot, Scheme scheme = Scheme::semi_implicit, Dynamics dynamics = Dynamics::exact,
                  std::shared_ptr<const Terrain> terrain = nullptr, bool locate_touchdown = true,
                  double contact_tolerance = 1e-9, std::optional<double> friction = std::nullopt,
                  std::vector<std::string> leg_names = {});
  /// The same from the config's strings ("euler" / "semi_implicit", "exact" / "thesis").
  RigidIntegrator(const Robot& robot, const std::string& scheme, const std::string& dynamics,
                  std::shared_ptr<const Terrain> terrain, bool locate_touchdown = true, double contact_tolerance = 1e-9,
                  std::optional<double> friction = std::nullopt, std::vector<std::string> leg_names = {});
  RigidIntegrator(const RigidIntegrator&) = delete;
  RigidIntegrator& operator=(const RigidIntegrator&) = delete;

  /// Advance by dt from ``terms`` (= compute_terms(q, v) at the start) with tau (+ the optional
  /// external_force, nv, e.g. body_wrench_force) held constant. ``state``: the contact state at
  /// the start; on success it is set to the state at the end (also result.state); unchanged if
  /// the step throws. Returns a reference to the integrator's result buffer (valid until the
  /// next step; ``terms`` may be the previous result's terms). Throws InvalidInputError,
  /// NonFiniteError (bad dt, tau, external_force, contact state), SingularJacobianError, and
  /// SolverError "step of <dt> s needed more than <2N+4> sub-steps".
  const StepResult& step(const ModelTerms& terms, const Vector& tau, ContactState& state, double dt,
                         const Vector* external_force = nullptr) override;

  /// compute_terms(q, v) with the integrator's pinocchio::Data (for the first step of a run).
  void compute_terms(const Vector& q, const Vector& v, ModelTerms& terms) override;
  /// Feet within tolerance (m) of the ground at the terms' foot positions start on it.
  ContactState initial_state(const ModelTerms& terms, double tolerance = 1e-6) const;

  /// The last dynamics evaluation of the last step (the reference's StepResult.dynamics).
  const ContactDynamicsResult& last_dynamics() const { return dynamics_; }

  const Robot& robot() const { return robot_; }
  const Terrain& ground() const { return *ground_; }
  Scheme scheme() const { return scheme_; }
  Dynamics dynamics() const { return dynamics_mode_; }
  bool locates_touchdown() const { return locate_touchdown_; }
  double contact_tolerance() const { return contact_tolerance_; }
  std::optional<double> friction() const { return friction_; }
  int max_substeps() const { return max_substeps_; }

 private:
  /// Step 1 of 3.2.1 at *terms: impact for free feet at the ground moving down (and ``due``
  /// ones). Returns true if a foot touched (then touched_, impulses_, released_ are set and
  /// *terms points at the post-impact terms).
  bool touchdown(const ModelTerms*& terms, ContactState& state, const Mask* due);
  /// Sliding feet follow the ground; one whose slip reversed against the friction force (or
  /// stopped) sticks again.
  void update_sliding(const ModelTerms& terms, ContactState& state);
  /// One scheme update over h with dynamics_ evaluated at the start: into q_new_, v_new_.
  void advance(const ModelTerms& terms, const ContactState& state, double h);
  /// J v per foot (N x 3) into velocities_, without allocating.
  void foot_velocities(const ModelTerms& terms);
  /// The spare terms buffer that is not ``current``.
  ModelTerms& other_terms(const ModelTerms* current);

  const Robot& robot_;
  Scheme scheme_;
  Dynamics dynamics_mode_;
  std::shared_ptr<const Terrain> ground_;
  bool locate_touchdown_;
  double contact_tolerance_;
  std::optional<double> friction_;
  int max_substeps_;

  Layout layout_;
  CartesianSystem system_;
  ModelData data_;
  StepResult result_;
  ModelTerms spare_terms_;
  ContactDynamicsResult dynamics_;
  ImpactResult impact_;
  TouchdownWorkspace touchdown_workspace_;
  // Buffers of one step.
  Vector tau_, clearance_, along_, speed_, q_new_, v_new_, dv_, stacked_;
  FootMatrix normals_, surface_, target_, velocities_;
  Mask near_, touching_, held_, touched_, released_, was_sliding_, free_, due_, may_stop_;
};

}  // namespace stickinsect
