// Python twin: sim/physics/cartesian.py.
// The factorisation of the joint-space inertia M of a floating base with independent legs
// (thesis 3.1), for M^-1 in the cartesian system (cartesian.py's Cholesky of M, dpotrf).
//
// With the body's 6 velocities b and each leg's 3, M = [[M_bb, C], [C^T, D]], and D is block
// diagonal (3x3 per leg) because no two legs share a joint. Eliminating the legs first gives
// M^-1 by the Schur complement S = M_bb - sum_k C_k D_k^-1 C_k^T (6x6): a solve costs ~400
// flops instead of 2 nv^2, with no fill-in. The same maths as the reference's dense Cholesky,
// rounded differently (agreement ~1e-15 relative times cond(M)). If M's leg blocks are coupled
// (not a tree of independent legs) the dense Cholesky is used instead.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <array>
#include <vector>

#include "insect/robot.hpp"

namespace stickinsect {

/// The factorisation of M and its solves, legs first when the robot is a body with independent
/// 3-joint legs (exploiting the block structure), else the dense Cholesky.
class MassFactor {
 public:
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Matrix36 = Eigen::Matrix<double, 3, 6>;
  using Matrix63 = Eigen::Matrix<double, 6, 3>;

  /// structured false: always the dense Cholesky (the reference's factorisation; for tests).
  MassFactor(int nv, const std::vector<std::array<int, 3>>& leg_velocity_indices, bool structured = true);

  /// Factor M. Returns false if M is not positive definite (the caller reports dpotrf's info).
  bool compute(const Matrix& M);
  /// M^-1 rhs in place (rhs: nv x m or nv).
  void solve_in_place(Eigen::Ref<Matrix> rhs) const;
  void solve_in_place(Eigen::Ref<Vector> rhs) const;
  /// M^-1 J_c^T for the rows of the stacked foot Jacobian (3N x nv) in rows, into out
  /// (nv x rows.size()), and the Delassus matrix J_c M^-1 J_c^T into delassus. Structured: foot
  /// k's Jacobian rows are nonzero on the body and leg k's columns only (a tree of independent
  /// legs), which the products exploit.
  void foot_columns(const Matrix& foot_jacobian, const std::vector<int>& rows, Matrix& J_c, Matrix& out,
                    Matrix& delassus) const;
  /// True when the structured (legs-first) factor is in use.
  bool structured() const { return use_tree_; }

 private:
  void solve_column(double* x) const;  // M^-1 x in place, x of nv entries (structured)

  int nv_;
  std::vector<std::array<int, 3>> legs_;
  bool structured_ = true;                        // the layout allows it
  bool use_tree_ = false;                         // this M has independent legs
  std::vector<Eigen::LLT<Matrix3>> leg_factors_;  // D_k
  std::vector<Matrix63> coupling_;                // C_k = M(body, leg k)
  std::vector<Matrix36> leg_body_;                // E_k = D_k^-1 C_k^T
  Eigen::LLT<Matrix6> schur_;                     // S = M_bb - sum C_k E_k
  Eigen::LLT<Matrix> dense_;                      // fallback
  mutable std::vector<Vector3> leg_rhs_;          // workspace: D_k^-1 r_k per leg
};

}  // namespace stickinsect
