// Python twin: control/forces/qp.py.
// The force distribution as a quadratic programme (control/forces/qp.py): thesis (4.7) with the
// normal forces >= 0 by constraint, solved by OSQP (the C library of the reference's osqp wheel,
// set up once and warm-started) unless the unconstrained optimum already meets the constraints.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "control/forces/interface.hpp"

namespace stickinsect {

/// The force-distribution QP (control.forces.qp.QPSettings):
///
///   minimise  1/2 ||w_W (A f - w) / F||^2 + 1/2 eps ||f / F||^2
///   subject to  0 <= n . f_i <= f_max, |t_k . f_i| <= mu n . f_i (k = 1, 2) if mu is set,
///               f_i = 0 for feet in the air,
///
/// with A of (4.7) with its torque rows over length_scale and F the force scale.
struct QpSettings {
  std::optional<double> mu;                ///< friction coefficient of the pyramid; none: no friction constraint
  std::optional<double> max_normal_force;  ///< upper bound on each normal force (N); none: unbounded
  std::array<double, 6> wrench_weights{{1.0, 1.0, 1.0, 1.0, 1.0, 1.0}};  ///< w_W of the scaled wrench error
  double force_regularisation = 1e-5;                                    ///< eps
  double length_scale = 0.02;                                            ///< l (m), wrench.DEFAULT_LENGTH_SCALE
  std::optional<double> force_scale;  ///< F (N); none: the size of each call's scaled wrench
  std::string backend = "osqp";       ///< the core has only "osqp" (a persistent OSQP workspace)
  double eps_abs = 1e-7;              ///< OSQP settings (the rest are OSQP's defaults)
  double eps_rel = 1e-7;
  int max_iter = 4000;
  bool polishing = true;

  /// QPSettings.__post_init__'s checks, same messages. Throws InvalidInputError.
  void validate() const;
  /// Python's repr of the dataclass, for error messages.
  std::string repr() const;
};

/// The QP distributor with warm starts between calls (control.forces.qp.QPForceDistributor,
/// backend "osqp"). The OSQP problem is set up once for all n_feet feet with a fixed sparsity
/// pattern (feet in the air have their forces bounded to zero); each call updates P, q, the bounds
/// and, when the ground frame changes, A, and warm-starts from the previous answer. The QP is in
/// forces divided by the force scale. "solved inaccurate" answers are used (and counted).
class QpDistributor : public ForceDistributor {
 public:
  /// Throws InvalidInputError for n_feet < 1 or bad settings (QPSettings' messages).
  explicit QpDistributor(int n_feet, const QpSettings& settings = QpSettings());
  ~QpDistributor() override;
  QpDistributor(const QpDistributor&) = delete;
  QpDistributor& operator=(const QpDistributor&) = delete;

  /// Ground forces (N x 3) for the feet in contact that best produce ``wrench`` (distribute()):
  /// inputs checked like the reference's (InvalidInputError, NonFiniteError); SolverError when
  /// OSQP reports neither "solved" nor "solved inaccurate".
  Distribution distribute(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                          const Matrix3& ground_frame) override;
  /// As a fresh distributor: no warm start, and OSQP is set up anew on its next use.
  void reset() override;

  /// For tests: the OSQP path even where the closed form would answer (the reference's
  /// _scaled_problem, _bounds, _solve_osqp, _result); raises SolverError like distribute().
  Distribution distribute_with_solver(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                                      const Matrix3& ground_frame);

  /// For tests: the reference's _scaled_problem (P, q, force scale) of these inputs, read
  /// through P(), q(), force_scale() (the next distribute() overwrites them).
  void compute_scaled_problem(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench) {
    scaled_problem(feet, in_contact, wrench);
  }
  const Matrix& P() const { return P_; }
  const Vector& q() const { return q_; }
  double force_scale() const { return force_scale_; }

  int n_feet() const { return n_feet_; }
  const QpSettings& settings() const { return settings_; }
  int solves() const { return solves_; }                        ///< OSQP solves so far
  int inaccurate_solves() const { return inaccurate_solves_; }  ///< of which "solved inaccurate"
  /// OSQP's status_polish of the last solve (1 polished, -1 failed, 0 not performed / closed form).
  int polish_status() const { return polish_status_; }
  const Vector& previous() const { return previous_; }  ///< scaled forces of the last answer (warm start)
  /// The dual warm start (8N), or none (the reference's _previous_dual is None).
  std::optional<Vector> previous_dual() const;

 private:
  void check(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench, const Matrix3& frame) const;
  Distribution distribute_checked(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                                  const Matrix3& frame, bool closed_form);
  Distribution no_contact(const FootMatrix& feet, const Vector6& wrench);
  void scaled_problem(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench);
  bool unconstrained_optimum(const Mask& in_contact, const Matrix3& frame);
  void compute_bounds(const Mask& in_contact);
  void fill_constraint_values(const Matrix3& frame);
  void setup_osqp(const Matrix3& frame);
  void solve_osqp(const Matrix3& frame);
  Distribution result(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench, const Matrix3& frame);
  [[noreturn]] void fail(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench) const;

  int n_feet_;
  QpSettings settings_;
  Vector6 weights_sq_;
  Matrix grasp_;     ///< 6 x 3N, (4.7) over the length scale, zero columns for feet in the air
  Matrix weighted_;  ///< 3N x 6, grasp^T w_W^2
  Matrix P_;         ///< 3N x 3N
  Vector q_;         ///< 3N
  double force_scale_ = 1.0;
  Vector x_;              ///< scaled forces of this call (3N)
  Vector previous_;       ///< scaled forces of the last answer
  Vector previous_dual_;  ///< 8N
  bool has_previous_dual_ = false;
  Eigen::LLT<Matrix, Eigen::Upper> llt_;  ///< the closed form: LAPACK dposv reads the upper triangle
  Vector rhs_;

  // The OSQP problem: P's upper triangle (dense, CSC), A of 8N rows with 6 entries per column.
  struct Osqp;                  ///< OSQP's solver and the CSC arrays (osqp.h stays in the .cpp)
  std::unique_ptr<Osqp> osqp_;  ///< set up on the first call the closed form does not answer
  Vector lower_, upper_;        ///< 8N, clipped to +-OSQP_INFTY
  Matrix3 ground_frame_;        ///< the frame A was last set for
  std::string status_;
  int iterations_ = 0;
  int polish_status_ = 0;
  int solves_ = 0;
  int inaccurate_solves_ = 0;
};

}  // namespace stickinsect
