// The thesis's force distribution (eq. 4.7), the reference: minimum-norm least squares,
// dropping legs whose normal force comes out negative (section 4.2.3). Mirrors
// control/forces/svd.py's SVDForceDistributor ("svd").
//
// The reference solves with LAPACK's dgelsd (an SVD, singular values <= SVD_RCOND * s_1
// treated as zero). The core solves the same minimum-norm least-squares problem with
// Eigen's CompleteOrthogonalDecomposition (rank threshold SVD_RCOND): the answer is unique
// for a given rank, so the two agree to round-off (measured in tests/sim/core/test_body.py);
// JacobiSVD (the same truncation rule as dgelsd, ~3x slower) can be chosen instead.
#pragma once

#include <Eigen/QR>
#include <Eigen/SVD>

#include <string>
#include <vector>

#include "force_distributor.hpp"
#include "wrench.hpp"

namespace stickinsect {

/// A normal force below -NEGATIVE_TOLERANCE * force_scale counts as negative (4.2.3).
constexpr double NEGATIVE_TOLERANCE = 1e-12;
/// Relative singular value below which a direction counts as rank-deficient (dgelsd's rcond).
constexpr double SVD_RCOND = 1e-10;

/// Drop rules (4.2.3), svd.SVD_DROPS: which feet with a negative normal force leave per round.
enum class SvdDrop { most_negative, all_negative };
/// "most_negative" or "all_negative"; throws InvalidInputError (the reference's message) otherwise.
SvdDrop svd_drop_from_string(const std::string& drop);
std::string to_string(SvdDrop drop);

/// The Eigen decomposition that solves the minimum-norm least squares.
enum class SvdSolver { complete_orthogonal, jacobi };
/// "complete_orthogonal" or "jacobi"; throws InvalidInputError otherwise.
SvdSolver svd_solver_from_string(const std::string& solver);

/// Minimum-norm least squares of (4.7), dropping legs with negative normal force (4.2.3).
class SvdDistributor : public ForceDistributor {
 public:
  /// n_feet: the robot's feet (workspaces for 1..n_feet feet are allocated here; other
  /// numbers of feet work too, allocating on first use). length_scale: l of the wrench error
  /// (m, > 0); drop: the drop rule. Python: svd_from_config(config, n_feet, weight) =
  /// SVDForceDistributor(config.length_scale, config.svd_drop).
  explicit SvdDistributor(int n_feet, double length_scale = DEFAULT_LENGTH_SCALE,
                          SvdDrop drop = SvdDrop::most_negative,
                          SvdSolver solver = SvdSolver::complete_orthogonal);
  SvdDistributor(int n_feet, double length_scale, const std::string& drop,
                 const std::string& solver = "complete_orthogonal");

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
    Matrix matrix;      ///< 6 x 3k; identity rows written once, cross-product entries per solve
    Vector rhs;         ///< 6
    Vector solution;    ///< 3k
    Vector error;       ///< 6
    Eigen::CompleteOrthogonalDecomposition<Matrix> cod;
    Eigen::JacobiSVD<Matrix> svd;
  };
  Workspace& workspace_for(int k);
  void solve(Workspace& w);

  double length_scale_;
  SvdDrop drop_;
  SvdSolver solver_;
  std::vector<Workspace> workspaces_;  ///< index k - 1
  std::vector<int> active_, dropped_, gone_;
  std::vector<double> normals_;
};

}  // namespace stickinsect
