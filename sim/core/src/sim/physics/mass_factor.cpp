// The legs-first factorisation of M (see sim/physics/mass_factor.hpp).
#include "sim/physics/mass_factor.hpp"

namespace stickinsect {

namespace {

// L L^T x = b in place for each column of a fixed-height block (Eigen's generic triangular
// solve with a dynamic number of columns costs ~10^4 instructions of overhead at these sizes).
template <int N, class Factor, class Block>
void cholesky_solve_columns(const Factor& factor, Block&& block) {
  const auto& L = factor.matrixLLT();  // lower triangle holds L
  for (Eigen::Index c = 0; c < block.cols(); ++c) {
    double x[N];
    for (int i = 0; i < N; ++i) {
      double sum = block(i, c);
      for (int j = 0; j < i; ++j) sum -= L(i, j) * x[j];
      x[i] = sum / L(i, i);
    }
    for (int i = N - 1; i >= 0; --i) {
      double sum = x[i];
      for (int j = i + 1; j < N; ++j) sum -= L(j, i) * x[j];
      x[i] = sum / L(i, i);
    }
    for (int i = 0; i < N; ++i) block(i, c) = x[i];
  }
}

}  // namespace

MassFactor::MassFactor(int nv, const std::vector<std::array<int, 3>>& leg_velocity_indices, bool structured)
    : nv_(nv),
      legs_(leg_velocity_indices),
      structured_(structured),
      leg_factors_(leg_velocity_indices.size()),
      coupling_(leg_velocity_indices.size()),
      leg_body_(leg_velocity_indices.size()),
      dense_(nv) {
  // Legs and body must make up all nv velocities, each once.
  std::vector<int> seen(nv, 0);
  for (int i = 0; i < 6 && i < nv; ++i) ++seen[i];
  for (const auto& leg : legs_)
    for (int i : leg)
      if (i >= 0 && i < nv) ++seen[i];
  for (int used : seen) structured_ &= used == 1;
  structured_ &= nv == 6 + 3 * static_cast<int>(legs_.size());
  leg_rhs_.resize(legs_.size());
}

bool MassFactor::compute(const Matrix& M) {
  bool tree = structured_ && M.rows() == nv_;
  const int n = static_cast<int>(legs_.size());
  // Independent legs: M's leg-leg blocks are exactly zero (CRBA fills ancestor pairs only).
  for (int a = 0; a < n && tree; ++a)
    for (int b = a + 1; b < n && tree; ++b)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) tree &= M(legs_[a][i], legs_[b][j]) == 0.0;
  use_tree_ = tree;
  if (!tree) {
    dense_.compute(M);
    return dense_.info() == Eigen::Success;
  }
  Matrix6 S = M.topLeftCorner<6, 6>();
  for (int k = 0; k < n; ++k) {
    const auto& I = legs_[k];
    Matrix3 D;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) D(i, j) = M(I[i], I[j]);
      coupling_[k].col(i) = M.block<6, 1>(0, I[i]);
    }
    leg_factors_[k].compute(D);
    if (leg_factors_[k].info() != Eigen::Success) return false;
    leg_body_[k] = coupling_[k].transpose();
    cholesky_solve_columns<3>(leg_factors_[k], leg_body_[k]);
    S.noalias() -= coupling_[k] * leg_body_[k];
  }
  schur_.compute(S);
  return schur_.info() == Eigen::Success;
}

void MassFactor::solve_column(double* x) const {
  // t = r_b - sum_k C_k D_k^-1 r_k;  x_b = S^-1 t;  x_k = D_k^-1 r_k - E_k x_b
  const int n = static_cast<int>(legs_.size());
  Eigen::Map<Eigen::Matrix<double, 6, 1>> body(x);
  Eigen::Matrix<double, 6, 1> t = body;
  for (int k = 0; k < n; ++k) {
    const auto& I = legs_[k];
    Vector3& y = leg_rhs_[k];
    y = Vector3(x[I[0]], x[I[1]], x[I[2]]);
    cholesky_solve_columns<3>(leg_factors_[k], y);
    t.noalias() -= coupling_[k] * y;
  }
  cholesky_solve_columns<6>(schur_, t);
  body = t;
  for (int k = 0; k < n; ++k) {
    const auto& I = legs_[k];
    const Vector3 leg = leg_rhs_[k] - leg_body_[k] * t;
    for (int i = 0; i < 3; ++i) x[I[i]] = leg[i];
  }
}

void MassFactor::solve_in_place(Eigen::Ref<Matrix> rhs) const {
  if (!use_tree_) {
    dense_.solveInPlace(rhs);
    return;
  }
  for (Eigen::Index c = 0; c < rhs.cols(); ++c) solve_column(rhs.col(c).data());
}

void MassFactor::solve_in_place(Eigen::Ref<Vector> rhs) const {
  if (!use_tree_) {
    dense_.solveInPlace(rhs);
    return;
  }
  solve_column(rhs.data());
}

void MassFactor::foot_columns(const Matrix& foot_jacobian, const std::vector<int>& rows, Matrix& J_c, Matrix& out,
                              Matrix& delassus) const {
  const Eigen::Index m = static_cast<Eigen::Index>(rows.size());
  J_c.resize(m, nv_);
  for (Eigen::Index i = 0; i < m; ++i) J_c.row(i) = foot_jacobian.row(rows[i]);
  out = J_c.transpose();
  delassus.resize(m, m);
  if (!use_tree_) {
    dense_.solveInPlace(out);
    delassus.noalias() = J_c * out;
    return;
  }
  for (Eigen::Index c = 0; c < m; ++c) solve_column(out.col(c).data());
  // G(a, c) = J_c(a, :) x_c over the 9 nonzeros of row a: the body's 6 and its leg's 3.
  for (Eigen::Index a = 0; a < m; ++a) {
    const auto& I = legs_[rows[a] / 3];
    for (Eigen::Index c = 0; c < m; ++c) {
      const double* x = out.col(c).data();
      double sum = 0.0;
      for (int j = 0; j < 6; ++j) sum += J_c(a, j) * x[j];
      for (int j = 0; j < 3; ++j) sum += J_c(a, I[j]) * x[I[j]];
      delassus(a, c) = sum;
    }
  }
}

}  // namespace stickinsect
