// Coulomb friction at the feet (friction.py): the cone, the mixed stick/slide system.
#include "sim/physics/friction.hpp"

#include <Eigen/LU>

#include "common/errors.hpp"
#include "sim/physics/inputs.hpp"

namespace stickinsect {

std::optional<double> check_friction(std::optional<double> mu) {
  if (!mu) return mu;
  if (!(std::isfinite(*mu) && *mu >= 0.0))
    throw InvalidInputError("friction coefficient mu must be finite and >= 0, got " + python_repr(*mu));
  return mu;
}

FootMatrix tangential_parts(const FootMatrix& vectors, const FootMatrix& normals) {
  FootMatrix out(vectors.rows(), 3);
  for (int k = 0; k < vectors.rows(); ++k) {
    const double normal = einsum_dot(vectors, normals, k);
    for (int i = 0; i < 3; ++i) out(k, i) = vectors(k, i) - normal * normals(k, i);
  }
  return out;
}

Mask outside_cone(const FootMatrix& forces, const FootMatrix& normals, double mu, const Mask& held) {
  const FootMatrix tangential = tangential_parts(forces, normals);
  Mask out(held.size());
  for (int k = 0; k < forces.rows(); ++k) {
    const double normal = einsum_dot(forces, normals, k);
    const double size = row_norm(tangential, k);
    const double bound = mu * std::max(normal, 0.0);
    out[k] = held[k] && size > bound * (1.0 + 1e-9) + 1e-12 * (1.0 + std::abs(normal));
  }
  return out;
}

FootMatrix unit_tangential(const FootMatrix& forces, const FootMatrix& normals) {
  FootMatrix tangential = tangential_parts(forces, normals);
  for (int k = 0; k < forces.rows(); ++k) {
    const double norm = row_norm(tangential, k);
    if (norm > 0.0)
      tangential.row(k) /= norm;
    else
      tangential.row(k).setZero();
  }
  return tangential;
}

void mixed_system(CartesianSystem& system, const Mask& stick, const Mask& slide, const FootMatrix& normals,
                  const FootMatrix& directions, double mu, MixedSystem& out) {
  const Layout& layout = system.layout();
  const Matrix& J = system.foot_jacobian();
  const int nv = layout.nv;
  layout.contact_rows(stick, out.rows);
  out.sliders.clear();
  for (int k = 0; k < layout.n_feet; ++k)
    if (slide[k]) out.sliders.push_back(k);
  const int n_rows = static_cast<int>(out.rows.size());
  const int n_slide = static_cast<int>(out.sliders.size());
  const int m = n_rows + n_slide;
  out.W.resize(n_slide, 3);
  out.C.resize(m, nv);
  Matrix B(m, nv);
  for (int i = 0; i < n_rows; ++i) {
    out.C.row(i) = J.row(out.rows[i]);
    B.row(i) = J.row(out.rows[i]);
  }
  for (int s = 0; s < n_slide; ++s) {
    const int k = out.sliders[s];
    for (int i = 0; i < 3; ++i) out.W(s, i) = normals(k, i) + mu * directions(k, i);
    // einsum("ki,kij->kj"): n_0 J_0 + n_1 J_1 + n_2 J_2, row by row of the foot's Jacobian
    out.C.row(n_rows + s) = normals(k, 0) * J.row(3 * k) + normals(k, 1) * J.row(3 * k + 1);
    out.C.row(n_rows + s) += normals(k, 2) * J.row(3 * k + 2);
    B.row(n_rows + s) = out.W(s, 0) * J.row(3 * k) + out.W(s, 1) * J.row(3 * k + 1);
    B.row(n_rows + s) += out.W(s, 2) * J.row(3 * k + 2);
  }
  out.M_inverse_BT = B.transpose();
  system.solve_mass_in_place(Eigen::Ref<Matrix>(out.M_inverse_BT));
  out.A.noalias() = out.C * out.M_inverse_BT;
}

Vector solve_mixed(const Matrix& A, const Vector& rhs) {
  const Eigen::PartialPivLU<Matrix> lu(A);
  const auto& factors = lu.matrixLU();
  for (Eigen::Index i = 0; i < factors.rows(); ++i)
    if (factors(i, i) == 0.0) throw SolverError("contact system with sliding feet is singular: Singular matrix");
  return lu.solve(rhs);
}

FootMatrix mixed_forces(int n_feet, const Rows& rows, const std::vector<int>& sliders, const FootMatrix& W,
                        const Vector& lam) {
  FootMatrix forces = FootMatrix::Zero(n_feet, 3);
  const int n_rows = static_cast<int>(rows.size());
  for (int i = 0; i < n_rows; ++i) forces.data()[rows[i]] = lam[i];
  for (std::size_t s = 0; s < sliders.size(); ++s) forces.row(sliders[s]) = lam[n_rows + s] * W.row(s);
  return forces;
}

void sliding_solve(CartesianSystem& system, const Vector& a0, VectorRef drift, const Mask& stick, const Mask& slide,
                   const FootMatrix& normals, const FootMatrix& directions, double mu, Vector& a, Vector& xddot,
                   FootMatrix& forces) {
  MixedSystem mixed;
  mixed_system(system, stick, slide, normals, directions, mu, mixed);
  const int n_rows = static_cast<int>(mixed.rows.size());
  Vector drift_C(n_rows + mixed.sliders.size());
  for (int i = 0; i < n_rows; ++i) drift_C[i] = drift[mixed.rows[i]];
  for (std::size_t s = 0; s < mixed.sliders.size(); ++s) {
    const int k = mixed.sliders[s];
    drift_C[n_rows + s] =
        (normals(k, 0) * drift[3 * k] + normals(k, 2) * drift[3 * k + 2]) + normals(k, 1) * drift[3 * k + 1];
  }
  Vector rhs = -(mixed.C * a0);
  rhs -= drift_C;
  const Vector lam = solve_mixed(mixed.A, rhs);
  a = a0;
  a.noalias() += mixed.M_inverse_BT * lam;
  cartesian_acceleration(system, a, drift, mixed.rows, xddot);
  forces = mixed_forces(system.layout().n_feet, mixed.rows, mixed.sliders, mixed.W, lam);
}

void friction_state(const Mask& mask, const Mask* sliding, const FootMatrix* directions, Mask& sliding_out,
                    FootMatrix& directions_out) {
  const int n = static_cast<int>(mask.size());
  sliding_out.assign(n, false);
  if (sliding != nullptr)
    for (int k = 0; k < n; ++k) sliding_out[k] = (*sliding)[k] && mask[k];
  if (directions == nullptr) {
    directions_out = FootMatrix::Zero(n, 3);
  } else {
    directions_out = *directions;
    // numpy.nan_to_num: NaN -> 0, +-inf -> the largest finite magnitude
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < 3; ++i) {
        double& d = directions_out(k, i);
        if (std::isnan(d))
          d = 0.0;
        else if (std::isinf(d))
          d = d > 0 ? std::numeric_limits<double>::max() : -std::numeric_limits<double>::max();
      }
  }
}

}  // namespace stickinsect
