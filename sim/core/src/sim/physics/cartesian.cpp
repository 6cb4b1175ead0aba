// The cartesian coordinates of thesis 3.2.1 and the factorisations of one state (cartesian.py).
#include "sim/physics/cartesian.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>
#include <cstdio>
#include <limits>

#include "common/errors.hpp"

namespace stickinsect {

std::uint32_t mask_bits(const Mask& mask) {
  std::uint32_t bits = 0;
  for (std::size_t k = 0; k < mask.size(); ++k)
    if (mask[k]) bits |= std::uint32_t{1} << k;
  return bits;
}

int count(const Mask& mask) {
  int n = 0;
  for (bool held : mask) n += held ? 1 : 0;
  return n;
}

// ---------------------------------------------------------------------------- layout
Layout::Layout(const Robot& robot, std::vector<std::string> names)
    : n_feet(robot.n_feet),
      nv(robot.nv),
      gravity(robot.gravity_magnitude),
      weight(robot.total_mass * robot.gravity_magnitude),
      singular_tolerance(robot.singular_tolerance),
      leg_velocity_indices(robot.leg_velocity_indices),
      leg_names(std::move(names)) {
  if (n_feet > 31) throw InvalidInputError("the contact core handles at most 31 feet");
  if (leg_names.empty()) leg_names = robot.foot_frame_names;
  if (static_cast<int>(leg_names.size()) != n_feet)
    throw InvalidInputError("leg_names and foot_frames must have the same length");
  up = FootMatrix::Zero(n_feet, 3);
  up.col(2).setOnes();
}

void Layout::contact_rows(const Mask& mask, Rows& rows) const {
  rows.clear();
  for (int k = 0; k < n_feet; ++k)
    if (mask[k])
      for (int i = 0; i < 3; ++i) rows.push_back(3 * k + i);
}

Rows Layout::contact_rows(const Mask& mask) const {
  Rows rows;
  rows.reserve(3 * n_feet);
  contact_rows(mask, rows);
  return rows;
}

void Layout::partition(const Mask& mask, Rows& free, Rows& constrained) const {
  free.clear();
  constrained.clear();
  for (int i = 0; i < 6; ++i) free.push_back(i);
  for (int k = 0; k < n_feet; ++k)
    for (int i = 0; i < 3; ++i) (mask[k] ? constrained : free).push_back(6 + 3 * k + i);
}

// ---------------------------------------------------------------------------- J^-1 and legs
namespace {

std::string format_e3(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3e", value);
  return buffer;
}

// LAPACK dpotrf's info for a matrix Eigen's LLT refused: the order of the first leading minor
// that is not positive definite (unblocked Cholesky on the lower triangle).
int cholesky_info(const Matrix& matrix) {
  const int n = static_cast<int>(matrix.rows());
  Matrix L = matrix.triangularView<Eigen::Lower>();
  for (int j = 0; j < n; ++j) {
    double d = L(j, j) - L.row(j).head(j).squaredNorm();
    if (!(d > 0.0)) return j + 1;
    d = std::sqrt(d);
    L(j, j) = d;
    for (int i = j + 1; i < n; ++i) L(i, j) = (L(i, j) - L.row(i).head(j).dot(L.row(j).head(j))) / d;
  }
  return n > 0 ? n : 1;  // LLT failed where the unblocked one did not (round-off): name the last
}

}  // namespace

void check_legs_regular(const Layout& layout, const std::vector<Matrix3>& leg_jacobians) {
  for (int leg = 0; leg < layout.n_feet; ++leg) {
    // GCC (-O3) reports Eigen's 3 x 3 JacobiSVD's singular values as maybe uninitialized: a false
    // positive (compute() writes all three), silenced here only.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning (nor this false positive)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
    const double sigma_min = Eigen::JacobiSVD<Matrix3>(leg_jacobians[leg]).singularValues()(2);
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
    if (sigma_min < layout.singular_tolerance)
      throw SingularJacobianError(leg, sigma_min, layout.singular_tolerance,
                                  "leg " + layout.leg_names[leg] + ": Jacobian is singular (smallest singular value " +
                                      format_e3(sigma_min) + " m below the limit " +
                                      format_e3(layout.singular_tolerance) + " m)");
  }
}

namespace {

// cartesian._check_legs_regular: sigma_min >= |det| / (sigma_1 sigma_2) and
// sigma_1 sigma_2 <= |D|_F^2 / 2, a cheap sufficient test; only a failing leg gets the SVD.
void check_legs_regular_fast(const Layout& layout, const ModelTerms& terms) {
  double smallest = std::numeric_limits<double>::infinity();
  for (int leg = 0; leg < layout.n_feet; ++leg) {
    const Matrix3& block = terms.leg_jacobians[leg];
    const double ratio = std::abs(block.determinant()) / block.squaredNorm();
    if (std::isnan(ratio)) {
      smallest = ratio;
      break;
    }
    smallest = std::min(smallest, ratio);
  }
  if (!(2.0 * smallest >= layout.singular_tolerance)) check_legs_regular(layout, terms.leg_jacobians);
}

}  // namespace

void leg_jacobian_inverses(const Layout& layout, const ModelTerms& terms, std::vector<Matrix3>& inverses) {
  inverses.resize(layout.n_feet);
  double largest = 0.0;
  for (int leg = 0; leg < layout.n_feet; ++leg) {
    const Matrix3& block = terms.leg_jacobians[leg];
    bool invertible = true;
    block.computeInverseWithCheck(inverses[leg], invertible, 0.0);
    if (!invertible) {
      check_legs_regular(layout, terms.leg_jacobians);
      throw SolverError("leg " + layout.leg_names[leg] + ": Jacobian is exactly singular (numpy: Singular matrix)");
    }
    largest = std::max(largest, inverses[leg].squaredNorm());
  }
  // sigma_min(J_ii) = 1 / |J_ii^-1|_2 >= 1 / |J_ii^-1|_F: only when this fails is the SVD needed.
  if (largest * layout.singular_tolerance * layout.singular_tolerance > 1.0 || std::isnan(largest))
    check_legs_regular(layout, terms.leg_jacobians);
}

// ---------------------------------------------------------------------------- system
CartesianSystem::CartesianSystem(const Layout& layout, bool structured_mass)
    : layout_(&layout),
      mass_factor_(layout.nv, layout.leg_velocity_indices, structured_mass),
      J_inverse_(Matrix::Zero(layout.nv, layout.nv)),
      Lambda_(layout.nv, layout.nv),
      leg_inverses_(layout.n_feet),
      contacts_(std::size_t{1} << layout.n_feet),
      contact_generation_(std::size_t{1} << layout.n_feet, 0) {
  J_inverse_.topLeftCorner<6, 6>().setIdentity();
}

void CartesianSystem::reset(const ModelTerms& terms, bool with_inertia) {
  terms_ = &terms;
  with_inertia_ = with_inertia;
  mass_factored_ = false;
  J_inverse_built_ = false;
  Lambda_built_ = false;
  ++generation_;
  if (with_inertia)
    check_legs_regular_fast(*layout_, terms);
  else
    J_inverse();
}

namespace {
void factor_mass(MassFactor& factor, const Matrix& M) {
  if (!factor.compute(M))
    throw SolverError("mass matrix is not positive definite (LAPACK dpotrf info " + std::to_string(cholesky_info(M)) +
                      ")");
}
}  // namespace

Vector CartesianSystem::solve_mass(const Vector& rhs) {
  Vector out = rhs;
  solve_mass_in_place(Eigen::Ref<Vector>(out));
  return out;
}

void CartesianSystem::solve_mass_in_place(Eigen::Ref<Matrix> rhs) {
  if (!mass_factored_) {
    factor_mass(mass_factor_, terms_->M);
    mass_factored_ = true;
  }
  mass_factor_.solve_in_place(rhs);
}

void CartesianSystem::solve_mass_in_place(Eigen::Ref<Vector> rhs) {
  if (!mass_factored_) {
    factor_mass(mass_factor_, terms_->M);
    mass_factored_ = true;
  }
  mass_factor_.solve_in_place(rhs);
}

const ContactFactor& CartesianSystem::contact_factor(const Mask& mask) {
  const std::uint32_t key = mask_bits(mask);
  ContactFactor& found = contacts_[key];
  if (contact_generation_[key] != generation_) {
    layout_->contact_rows(mask, found.rows);
    if (!mass_factored_) {
      factor_mass(mass_factor_, terms_->M);
      mass_factored_ = true;
    }
    mass_factor_.foot_columns(terms_->foot_jacobians, found.rows, found.J_c, found.M_inverse_J_cT, found.delassus);
    const Matrix& G = found.delassus;
    found.factor.compute(G);
    if (found.factor.info() != Eigen::Success)
      throw SolverError("Delassus matrix is not positive definite (LAPACK dpotrf info " +
                        std::to_string(cholesky_info(G)) + ")");
    contact_generation_[key] = generation_;
  }
  return found;
}

Vector CartesianSystem::solve_delassus(const ContactFactor& factor, const Vector& rhs) const {
  return factor.factor.solve(rhs);
}

const Matrix& CartesianSystem::J_inverse() {
  if (!J_inverse_built_) {
    const Layout& layout = *layout_;
    leg_jacobian_inverses(layout, *terms_, leg_inverses_);
    for (int leg = 0; leg < layout.n_feet; ++leg) {
      const auto& legs = layout.leg_velocity_indices[leg];
      const Matrix3& inverse = leg_inverses_[leg];
      const Eigen::Matrix<double, 3, 6> body = terms_->foot_jacobians.block<3, 6>(3 * leg, 0);
      const Eigen::Matrix<double, 3, 6> coupling = -(inverse * body);
      for (int i = 0; i < 3; ++i) {
        J_inverse_.block<1, 6>(legs[i], 0) = coupling.row(i);
        J_inverse_.block<1, 3>(legs[i], 6 + 3 * leg) = inverse.row(i);
      }
    }
    J_inverse_built_ = true;
  }
  return J_inverse_;
}

const Matrix& CartesianSystem::Lambda() {
  if (!with_inertia_) throw InvalidInputError("Lambda is not available in thesis dynamics (with_inertia=False)");
  if (!Lambda_built_) {
    const Matrix& P = J_inverse();
    const Matrix PT_M = P.transpose() * terms_->M;
    Lambda_.noalias() = PT_M * P;
    Lambda_built_ = true;
  }
  return Lambda_;
}

Vector CartesianSystem::cartesian_velocity(const Vector& v) const {
  Vector xdot(layout_->nv);
  cartesian_velocity(v, xdot);
  return xdot;
}

void CartesianSystem::cartesian_velocity(const Vector& v, Vector& xdot) const {
  xdot.resize(layout_->nv);
  xdot.head<6>() = v.head<6>();
  xdot.tail(xdot.size() - 6).noalias() = terms_->foot_jacobians * v;
}

// ---------------------------------------------------------------------------- helpers
void cartesian_acceleration(const CartesianSystem& system, const Vector& a, VectorRef drift, const Rows& rows,
                            Vector& xddot) {
  const int nv = system.layout().nv;
  xddot.resize(nv);
  xddot.head<6>() = a.head<6>();
  auto feet = xddot.tail(nv - 6);
  feet.noalias() = system.foot_jacobian() * a;
  feet += drift;
  for (int row : rows) feet[row] = 0.0;
}

Vector cartesian_acceleration(const CartesianSystem& system, const Vector& a, VectorRef drift, const Rows& rows) {
  Vector xddot;
  cartesian_acceleration(system, a, drift, rows, xddot);
  return xddot;
}

FootMatrix scatter_feet(const Mask& mask, const Vector& values) {
  FootMatrix out = FootMatrix::Zero(static_cast<Eigen::Index>(mask.size()), 3);
  int next = 0;
  for (std::size_t k = 0; k < mask.size(); ++k)
    if (mask[k]) {
      out.row(k) = values.segment<3>(next).transpose();
      next += 3;
    }
  return out;
}

}  // namespace stickinsect
