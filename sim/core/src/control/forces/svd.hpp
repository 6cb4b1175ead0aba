// Python twin: control/forces/svd.py.
// The thesis's force distribution (eq. 4.7), the reference: minimum-norm least squares,
// dropping legs whose normal force comes out negative (section 4.2.3). Mirrors
// control/forces/svd.py's SVDForceDistributor ("svd").
//
// The reference solves with LAPACK's dgelsd (an SVD, singular values <= SVD_RCOND * s_1
// treated as zero). The core solves the same minimum-norm least-squares problem, whose answer
// is unique for a given rank, so they agree to round-off, ~cond(A) eps (measured in
// tests/sim/core/test_body.py: <= 1e-14 of the largest force for l = 20 mm):
//  - "householder" (default): a Householder QR with column pivoting of A^T (3k x 6; dgeqp3's
//    algorithm, the one Eigen's ColPivHouseholderQR implements), A^T P = Q R, and
//    x = Q R^-T P^T b, written out on preallocated storage (no heap allocation; 2-4x faster
//    than the COD). Pivots below 1e-14 |R_00| (round-off: one or two feet, feet on a line)
//    end the factorisation at the rank r: then x = Q [z; 0], z the least squares of the 6 x r
//    system R^T z = P^T b (a complete orthogonal decomposition of A). A pivot between 1e-14
//    and 1e-7 |R_00| (feet within ~1e-9 l of a line, near dgelsd's rank threshold) hands the
//    solve to JacobiSVD, whose truncation rule is dgelsd's;
//  - "complete_orthogonal": Eigen's CompleteOrthogonalDecomposition of A (threshold SVD_RCOND);
//  - "jacobi": Eigen's JacobiSVD, dgelsd's own truncation rule (singular values below
//    SVD_RCOND s_1 dropped); the slowest.
#pragma once

#include <Eigen/QR>
#include <Eigen/SVD>

#include <string>
#include <vector>

#include "control/forces/interface.hpp"
#include "control/forces/wrench.hpp"

namespace stickinsect {

/// A normal force below -NEGATIVE_TOLERANCE * force_scale counts as negative (4.2.3).
constexpr double NEGATIVE_TOLERANCE = 1e-12;
/// Relative singular value below which a direction counts as rank-deficient (dgelsd's rcond).
constexpr double SVD_RCOND = 1e-10;

/// Drop rules (4.2.3), svd.SVD_DROPS: which feet with a negative normal force leave per round.
enum class SvdDrop { most_negative, all_negative };
/// "most_negative" or "all_negative"; throws InvalidInputError (the reference's message) otherwise.
SvdDrop svd_drop_from_string(const std::string& drop);
/// The drop rule's name, as svd.SVD_DROPS spells it.
std::string to_string(SvdDrop drop);

/// The Eigen decomposition that solves the minimum-norm least squares.
enum class SvdSolver { householder, complete_orthogonal, jacobi };
/// "householder", "complete_orthogonal" or "jacobi"; throws InvalidInputError otherwise.
SvdSolver svd_solver_from_string(const std::string& solver);

/// Minimum-norm least squares of (4.7), dropping legs with negative normal force (4.2.3).
class SvdDistributor : public ForceDistributor {
 public:
  /// n_feet: the robot's feet (workspaces for 1..n_feet feet are allocated here; other
  /// numbers of feet work too, allocating on first use). length_scale: l of the wrench error
  /// (m, > 0); drop: the drop rule. Python: svd_from_config(config, n_feet, weight) =
  /// SVDForceDistributor(config.length_scale, config.svd_drop).
  explicit SvdDistributor(int n_feet, double length_scale = DEFAULT_LENGTH_SCALE, SvdDrop drop = SvdDrop::most_negative,
                          SvdSolver solver = SvdSolver::householder);
  SvdDistributor(int n_feet, double length_scale, const std::string& drop, const std::string& solver = "householder");

  /// The interface's call: checks the inputs and the ground frame (^B R_I), takes its last
  /// column as the ground normal in body axes.
  Distribution distribute(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                          const Matrix3& ground_frame) override;
  /// The distribution for checked inputs, ``normal`` the ground normal in body axes
  /// (SVDForceDistributor._distribute).
  Distribution distribute_normal(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                                 const Vector3& normal);

  double length_scale() const { return length_scale_; }
  SvdDrop drop() const { return drop_; }
  SvdSolver solver() const { return solver_; }

 private:
  /// The (4.7) matrix, right-hand side and decomposition of one number of feet.
  struct Workspace {
    explicit Workspace(int k);
    Matrix matrix;    ///< 6 x 3k; identity rows written once, cross-product entries per solve
    Vector rhs;       ///< 6
    Vector solution;  ///< 3k
    Vector error;     ///< 6
    Eigen::Matrix<double, Eigen::Dynamic, 6> transposed;  ///< A^T, 3k x 6, then its QR in place
    Eigen::CompleteOrthogonalDecomposition<Matrix> cod;
    Eigen::JacobiSVD<Matrix> svd;
  };
  Workspace& workspace_for(int k);
  void solve(Workspace& w);
  /// The minimum-norm least squares from the pivoted QR of A^T, no heap allocation; false
  /// (the SVD must answer) when a pivot lies near the rank threshold.
  static bool solve_householder(Workspace& w);

  double length_scale_;
  SvdDrop drop_;
  SvdSolver solver_;
  std::vector<Workspace> workspaces_;  ///< index k - 1
  std::vector<int> active_, dropped_, gone_;
  std::vector<double> normals_;
};

}  // namespace stickinsect
