// Python twin: sim/physics/compliant.py.
// Compliant (spring-damper) foot contact with Coulomb friction (thesis 5.2.2, future work): the
// "compliant" contact model (sim/physics/compliant.py's CompliantContact and CompliantIntegrator).
// Each foot that has sunk into the ground (depth d = -gap >= 0 along the normal n) is held by
//     f = k_n d n - c_n (n . pdot) n - k_t P (p - a) - c_t P pdot,     P = I - n n^T,
// a the tangential anchor where it touched down, the force never pulling (n . f >= 0); Coulomb
// friction bounds |P f| <= mu n . f, a foot that asks for more slides with its anchor dragged
// along so that the spring stays on the cone's edge. The step is linearly implicit in the contact
// force: K = k_n n n^T + k_t P, D = c_n n n^T + c_t P, f+ = f(p, a) - (h K + D) J v+ and
//     (M + h J^T (h K + D) J) v+ = M v + h (tau - V - G + J^T f(p, a)),    q+ = q (+) h v+
// (M, V + G of thesis eq. 3.1, G of 3.31, J the foot Jacobians of 3.6), stable for any stiffness.
#pragma once

#include <Eigen/LU>

#include <memory>
#include <optional>
#include <string>

#include "sim/physics/contact_model.hpp"
#include "sim/physics/ground.hpp"
#include "sim/physics/state.hpp"

namespace stickinsect {

/// Default normal stiffness (N/m) and damping (N s/m) of compliant.py.
constexpr double DEFAULT_COMPLIANT_STIFFNESS = 500.0;
constexpr double DEFAULT_COMPLIANT_DAMPING = 0.5;

/// Linearly implicit Euler on spring-damper feet (compliant.CompliantIntegrator). The contact
/// state's in_contact holds the feet that press on the ground, anchors their tangential anchors,
/// sliding those on the edge of the friction cone. Holds its pinocchio::Data and buffers: not
/// copyable, not thread-safe.
class CompliantIntegrator : public ContactModel {
 public:
  /// robot: outlives the integrator. stiffness k_n (> 0), damping c_n (>= 0): per foot along the
  /// ground normal; tangential_stiffness k_t, tangential_damping c_t (>= 0; nullopt or NaN: the
  /// normal ones); friction mu (>= 0; nullopt or NaN: the tangential spring never slips);
  /// terrain: the ground (FlatGround at 0 if null). Throws InvalidInputError with
  /// CompliantContact's messages.
  CompliantIntegrator(const Robot& robot, double stiffness = DEFAULT_COMPLIANT_STIFFNESS,
                      double damping = DEFAULT_COMPLIANT_DAMPING,
                      std::optional<double> tangential_stiffness = std::nullopt,
                      std::optional<double> tangential_damping = std::nullopt,
                      std::optional<double> friction = std::nullopt, std::shared_ptr<const Terrain> terrain = nullptr);
  CompliantIntegrator(const CompliantIntegrator&) = delete;
  CompliantIntegrator& operator=(const CompliantIntegrator&) = delete;

  /// CompliantIntegrator.check_config: InvalidInputError unless dynamics is "exact".
  static void check_config(const std::string& dynamics);

  /// Advance by dt from ``terms`` (= compute_terms(q, v) at the start) with tau (+ the optional
  /// external_force, nv) held constant; ``state`` becomes the end state (unchanged if the step
  /// throws). Returns the integrator's result buffer (valid until the next step; ``terms`` may be
  /// the previous result's terms). Throws InvalidInputError, NonFiniteError (bad inputs) and
  /// SolverError ("compliant contact step is singular: Singular matrix", "compliant contact set
  /// did not settle in <2N+2> iterations").
  const StepResult& step(const ModelTerms& terms, const Vector& tau, ContactState& state, double dt,
                         const Vector* external_force = nullptr) override;

  /// compute_terms(q, v) with the integrator's pinocchio::Data.
  void compute_terms(const Vector& q, const Vector& v, ModelTerms& terms) override;
  /// Feet within tolerance (m) of the ground at the terms' foot positions start on it
  /// (ContactModel.initial_state).
  ContactState initial_state(const ModelTerms& terms, double tolerance = 1e-6) const;

  const Robot& robot() const { return robot_; }
  const Terrain& ground() const { return *ground_; }
  double stiffness() const { return stiffness_; }
  double damping() const { return damping_; }
  double k_t() const { return k_t_; }
  double c_t() const { return c_t_; }
  std::optional<double> friction() const { return friction_; }
  int max_iterations() const { return max_iterations_; }

 private:
  /// CompliantIntegrator._forces: per-foot f(p, a) into elastic_ and h K + D into gains_
  /// (zero for feet not pressing), from feet_, normals_, depth_, anchors_, pressing_, sliding_,
  /// slide_force_.
  void forces(const FootMatrix& feet, double h);

  const Robot& robot_;
  double stiffness_, damping_, k_t_, c_t_;
  std::optional<double> friction_;
  std::shared_ptr<const Terrain> ground_;
  int max_iterations_;

  ModelData data_;
  StepResult result_;
  ModelTerms spare_terms_;
  Eigen::PartialPivLU<Matrix> lu_;
  // Buffers of one step.
  Vector tau_, clearance_, depth_, generalized_, momentum_, rhs_, v_new_, dv_, q_new_, normal_;
  Matrix system_, sum_, gains_jacobian_;
  FootMatrix normals_, surface_, anchors_, elastic_, slide_force_, forces_;
  std::vector<Matrix3> gains_;
  Mask pressing_, sliding_, before_in_contact_, before_sliding_;
};

}  // namespace stickinsect
