// The SVD force distribution (control/forces/svd.py); see control/forces/svd.hpp.
#include "control/forces/svd.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/errors.hpp"

namespace stickinsect {

namespace {
/// Pivot ratios |R_ii| / |R_00| of the QR of A^T: below RANK_DEFICIENT the direction is
/// round-off (exactly rank-deficient supports give <= 7e-16: two feet, feet on a line), above
/// FULL_RANK it is kept. In between, within three orders of magnitude of dgelsd's SVD_RCOND
/// on the singular values, whose ratios the pivots' only bound, JacobiSVD decides as dgelsd.
constexpr double RANK_DEFICIENT = 1e-14;
constexpr double FULL_RANK = 1e-7;
}  // namespace

SvdDrop svd_drop_from_string(const std::string& drop) {
  if (drop == "most_negative") return SvdDrop::most_negative;
  if (drop == "all_negative") return SvdDrop::all_negative;
  throw InvalidInputError("drop must be one of ('most_negative', 'all_negative'), got '" + drop + "'");
}

std::string to_string(SvdDrop drop) { return drop == SvdDrop::most_negative ? "most_negative" : "all_negative"; }

SvdSolver svd_solver_from_string(const std::string& solver) {
  if (solver == "householder") return SvdSolver::householder;
  if (solver == "complete_orthogonal") return SvdSolver::complete_orthogonal;
  if (solver == "jacobi") return SvdSolver::jacobi;
  throw InvalidInputError("solver must be one of ('householder', 'complete_orthogonal', 'jacobi'), got '" + solver +
                          "'");
}

SvdDistributor::Workspace::Workspace(int k)
    : matrix(Matrix::Zero(6, 3 * k)),
      rhs(6),
      solution(3 * k),
      error(6),
      transposed(3 * k, 6),
      cod(6, 3 * k),
      svd(6, 3 * k, Eigen::ComputeThinU | Eigen::ComputeThinV) {
  for (int foot = 0; foot < k; ++foot) matrix.block<3, 3>(0, 3 * foot).setIdentity();
  cod.setThreshold(SVD_RCOND);
  svd.setThreshold(SVD_RCOND);
}

SvdDistributor::SvdDistributor(int n_feet, double length_scale, SvdDrop drop, SvdSolver solver)
    : length_scale_(check_length_scale(length_scale)), drop_(drop), solver_(solver) {
  if (n_feet < 0) throw InvalidInputError("n_feet must be >= 0, got " + std::to_string(n_feet));
  workspaces_.reserve(static_cast<size_t>(n_feet));
  for (int k = 1; k <= n_feet; ++k) workspaces_.emplace_back(k);
  active_.reserve(static_cast<size_t>(n_feet));
  dropped_.reserve(static_cast<size_t>(n_feet));
  gone_.reserve(static_cast<size_t>(n_feet));
  normals_.reserve(static_cast<size_t>(n_feet));
}

SvdDistributor::SvdDistributor(int n_feet, double length_scale, const std::string& drop, const std::string& solver)
    : SvdDistributor(n_feet, length_scale, svd_drop_from_string(drop), svd_solver_from_string(solver)) {}

SvdDistributor::Workspace& SvdDistributor::workspace_for(int k) {
  while (static_cast<int>(workspaces_.size()) < k) workspaces_.emplace_back(static_cast<int>(workspaces_.size()) + 1);
  return workspaces_[static_cast<size_t>(k - 1)];
}

bool SvdDistributor::solve_householder(Workspace& w) {
  // Householder QR with column pivoting of T = A^T (3k x 6; LAPACK dgeqp3's algorithm, the
  // column norms recomputed at each step rather than downdated), stopped at the numerical
  // rank r (first pivot norm <= SVD_RCOND times the first): T P = Q [R; 0], R = [R11 R12]
  // (r x 6) once the trailing block below the threshold is dropped. Then A = P R^T Q^T, and the
  // minimum-norm least-squares solution of A x = b is x = Q [z; 0] with z (r) the least-squares
  // solution of R^T z = P^T b (6 x r, full column rank; square triangular when r = 6).
  auto& t = w.transposed;
  const Eigen::Index n = t.rows();
  const int steps = static_cast<int>(std::min<Eigen::Index>(n, 6));
  t = w.matrix.transpose();
  std::array<int, 6> permutation{0, 1, 2, 3, 4, 5};
  Vector6 tau = Vector6::Zero();
  double largest_pivot = 0.0;
  int rank = 0;
  for (int i = 0; i < steps; ++i) {
    int pivot = i;
    double pivot_norm2 = -1.0;
    for (int j = i; j < 6; ++j) {
      const double norm2 = t.col(j).tail(n - i).squaredNorm();
      if (norm2 > pivot_norm2) {
        pivot_norm2 = norm2;
        pivot = j;
      }
    }
    const double pivot_norm = std::sqrt(pivot_norm2);
    if (i == 0) largest_pivot = pivot_norm;
    if (!(pivot_norm > RANK_DEFICIENT * largest_pivot)) break;  // the rest is round-off
    // Near dgelsd's threshold the pivots do not tell its rank decision: the SVD decides.
    if (!(pivot_norm > FULL_RANK * largest_pivot)) return false;
    if (pivot != i) {
      t.col(i).swap(t.col(pivot));
      std::swap(permutation[static_cast<size_t>(i)], permutation[static_cast<size_t>(pivot)]);
    }
    // The reflector H_i = I - tau_i v v^T, v = [1; essential], with H_i t(i:, i) = [beta; 0].
    const double alpha = t(i, i);
    const double tail2 = t.col(i).tail(n - i - 1).squaredNorm();
    double beta = alpha;
    if (tail2 > 0.0) {
      beta = std::sqrt(alpha * alpha + tail2);
      if (alpha >= 0.0) beta = -beta;
      t.col(i).tail(n - i - 1) /= alpha - beta;
      tau[i] = (beta - alpha) / beta;
    }
    t(i, i) = beta;
    for (int j = i + 1; j < 6; ++j) {
      double dot = t(i, j);
      for (Eigen::Index r = i + 1; r < n; ++r) dot += t(r, i) * t(r, j);
      const double scale = tau[i] * dot;
      t(i, j) -= scale;
      for (Eigen::Index r = i + 1; r < n; ++r) t(r, j) -= scale * t(r, i);
    }
    rank = i + 1;
  }
  Vector6 c;
  for (int j = 0; j < 6; ++j) c[j] = w.rhs[permutation[static_cast<size_t>(j)]];
  Vector6 z = Vector6::Zero();
  if (rank == 6) {
    for (int j = 0; j < 6; ++j) {  // forward substitution with R^T (lower triangular)
      double sum = c[j];
      for (int i = 0; i < j; ++i) sum -= t(i, j) * z[i];
      z[j] = sum / t(j, j);
    }
  } else if (rank > 0) {
    // One foot, two feet, feet on a line: least squares with R^T (6 x r), on fixed-size storage.
    using Tall = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
    Tall rt(6, rank);
    for (int i = 0; i < rank; ++i) {
      for (int j = 0; j < 6; ++j) rt(j, i) = j < i ? 0.0 : t(i, j);
    }
    const Eigen::HouseholderQR<Tall> least_squares(rt);
    z.head(rank) = least_squares.solve(c);
  }
  w.solution.setZero();
  w.solution.head(rank) = z.head(rank);
  for (int i = rank - 1; i >= 0; --i) {  // x = H_0 H_1 ... H_{r-1} [z; 0]
    double dot = w.solution[i];
    for (Eigen::Index r = i + 1; r < n; ++r) dot += t(r, i) * w.solution[r];
    const double scale = tau[i] * dot;
    w.solution[i] -= scale;
    for (Eigen::Index r = i + 1; r < n; ++r) w.solution[r] -= scale * t(r, i);
  }
  return true;
}

void SvdDistributor::solve(Workspace& w) {
  // Minimum-norm least squares (dgelsd in the reference): unique for the rank, whose
  // threshold SVD_RCOND the decompositions apply relative to their largest pivot.
  if (solver_ == SvdSolver::householder && solve_householder(w)) {
    // solved
  } else if (solver_ == SvdSolver::complete_orthogonal) {
    w.cod.compute(w.matrix);
    w.solution.noalias() = w.cod.solve(w.rhs);
  } else {  // jacobi, or householder near the rank threshold
    w.svd.compute(w.matrix);
    w.solution.noalias() = w.svd.solve(w.rhs);
  }
  if (!w.solution.allFinite()) {
    // dgelsd's info != 0 (its SVD did not converge) has no Eigen counterpart; a non-finite
    // answer is the failure the core can see.
    const long k = w.matrix.cols() / 3;
    Eigen::Matrix<double, Eigen::Dynamic, 3> scaled(k, 3);
    for (long j = 0; j < k; ++j) {
      scaled(j, 0) = w.matrix(5, 3 * j + 1);
      scaled(j, 1) = w.matrix(3, 3 * j + 2);
      scaled(j, 2) = w.matrix(4, 3 * j);
    }
    throw SolverError("least squares failed (non-finite solution) on feet " + python_nested_list(scaled));
  }
}

Distribution SvdDistributor::distribute(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                                        const Matrix3& ground_frame) {
  check_inputs(feet, in_contact, wrench);
  check_ground_frame(ground_frame);
  return distribute_normal(feet, in_contact, wrench, ground_frame.col(2));
}

Distribution SvdDistributor::distribute_normal(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                                               const Vector3& normal) {
  const int n_feet = static_cast<int>(feet.rows());
  const double ell = length_scale_;
  double scaled_wrench[6] = {wrench[0], wrench[1], wrench[2], wrench[3] / ell, wrench[4] / ell, wrench[5] / ell};
  double force_scale = std::abs(scaled_wrench[0]);
  for (int i = 1; i < 6; ++i) force_scale = std::max(force_scale, std::abs(scaled_wrench[i]));
  const double threshold = -NEGATIVE_TOLERANCE * force_scale;
  active_.clear();
  dropped_.clear();
  for (int i = 0; i < n_feet; ++i) {
    if (in_contact[static_cast<size_t>(i)]) active_.push_back(i);
  }
  const bool drop_all = drop_ == SvdDrop::all_negative;

  Distribution out;
  out.method = "svd";
  out.forces = FootMatrix::Zero(n_feet, 3);
  out.dropped_mask.assign(static_cast<size_t>(n_feet), false);
  bool have_forces = false, have_residual = false, tiny = false;
  int rounds = 0;
  while (!active_.empty()) {
    ++rounds;
    const int k = static_cast<int>(active_.size());
    Workspace& w = workspace_for(k);
    // The cross-product entries of (4.7) for the scaled feet, p^ = [[0, -z, y], [z, 0, -x], [-y, x, 0]].
    for (int j = 0; j < k; ++j) {
      const int foot = active_[static_cast<size_t>(j)];
      const double x = feet(foot, 0) / ell, y = feet(foot, 1) / ell, z = feet(foot, 2) / ell;
      const int c = 3 * j;
      w.matrix(3, c + 1) = -z;
      w.matrix(3, c + 2) = y;
      w.matrix(4, c) = z;
      w.matrix(4, c + 2) = -x;
      w.matrix(5, c) = -y;
      w.matrix(5, c + 1) = x;
    }
    for (int i = 0; i < 6; ++i) w.rhs[i] = scaled_wrench[i];
    solve(w);
    normals_.clear();
    for (int j = 0; j < k; ++j) {
      normals_.push_back(w.solution[3 * j] * normal[0] + w.solution[3 * j + 1] * normal[1] +
                         w.solution[3 * j + 2] * normal[2]);
    }
    // min(normals) and normals.index(lowest): the first of the lowest.
    int lowest_index = 0;
    for (int j = 1; j < k; ++j) {
      if (normals_[static_cast<size_t>(j)] < normals_[static_cast<size_t>(lowest_index)]) lowest_index = j;
    }
    const double lowest = normals_[static_cast<size_t>(lowest_index)];
    if (lowest >= threshold) {
      for (int j = 0; j < k; ++j) out.forces.row(active_[static_cast<size_t>(j)]) = w.solution.segment<3>(3 * j);
      have_forces = true;
      if (lowest >= 0.0) {
        // ||A x - b|| of the solve itself, summed in the reference's order.
        double sum = 0.0;
        for (int i = 0; i < 6; ++i) {
          double row = 0.0;
          for (int c = 0; c < 3 * k; ++c) row += w.matrix(i, c) * w.solution[c];
          w.error[i] = row - w.rhs[i];
          sum += w.error[i] * w.error[i];
        }
        out.residual = std::sqrt(sum);
        have_residual = true;
      } else {
        tiny = true;
      }
      break;
    }
    gone_.clear();
    if (drop_all) {
      for (int j = 0; j < k; ++j) {
        if (normals_[static_cast<size_t>(j)] < threshold) gone_.push_back(active_[static_cast<size_t>(j)]);
      }
    } else {
      gone_.push_back(active_[static_cast<size_t>(lowest_index)]);
    }
    for (int leg : gone_) dropped_.push_back(leg);
    active_.erase(std::remove_if(active_.begin(), active_.end(),
                                 [this](int leg) { return std::find(gone_.begin(), gone_.end(), leg) != gone_.end(); }),
                  active_.end());
  }
  if (have_forces && tiny) {
    // Exact zeros for round-off negatives above the threshold.
    for (int i = 0; i < n_feet; ++i) {
      const double n = out.forces(i, 0) * normal[0] + out.forces(i, 1) * normal[1] + out.forces(i, 2) * normal[2];
      if (n < 0.0) {
        for (int j = 0; j < 3; ++j) out.forces(i, j) -= n * normal[j];
      }
    }
  }
  if (!have_residual) out.residual = wrench_residual(feet, out.forces, wrench, ell);
  for (int leg : dropped_) out.dropped_mask[static_cast<size_t>(leg)] = true;
  out.legs_dropped = static_cast<int>(dropped_.size());
  out.iterations = rounds;
  return out;
}

}  // namespace stickinsect
