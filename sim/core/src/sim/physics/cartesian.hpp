// Python twin: sim/physics/cartesian.py.
// The cartesian coordinates of thesis 3.2.1 and the factorisations of one state
// (sim/physics/cartesian.py, the reference; names are the Python ones).
//
// x = (body pose, 6; the N feet in I, 3N), xdot = J v (3.5), xddot = J vdot + Jdot v (3.6), with
//   J = [[I, 0], [J_b, D]],   J^-1 = [[I, 0], [-D^-1 J_b, D^-1]]
// applied through the 3x3 leg blocks. A foot on the ground is a constant coordinate (3.4): its
// rows of x are the constrained rows c, every other row (body, feet in the air) is free, f.
// CartesianSystem holds, per state, one Cholesky factorisation of M and one of the Delassus
// matrix G_c = J_c M^-1 J_c^T per contact set; J^-1 and Lambda = J^-T M J^-1 on demand.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "insect/robot.hpp"
#include "sim/physics/mass_factor.hpp"

namespace stickinsect {

using Rows = std::vector<int>;
/// A read-only vector argument that binds a Vector or a Map without a copy (e.g. the feet's drift).
using VectorRef = const Eigen::Ref<const Vector>&;

/// The bit set of a contact mask (foot k is bit k); the key of the per-mask caches.
std::uint32_t mask_bits(const Mask& mask);
/// Number of true entries.
int count(const Mask& mask);

/// Index layout and constants of one robot (cartesian.Layout): built once per robot.
/// leg_names name the legs in SingularJacobianError (empty: the foot frame names).
struct Layout {
  explicit Layout(const Robot& robot, std::vector<std::string> leg_names = {});

  int n_feet = 0;
  int nv = 0;
  double gravity = 0.0;              ///< |g|: scales the acceleration tolerance
  double weight = 0.0;               ///< m |g|: scales the force / impulse tolerances
  double singular_tolerance = 1e-5;  ///< sigma_min limit of a leg block
  std::vector<std::array<int, 3>> leg_velocity_indices;
  std::vector<std::string> leg_names;
  FootMatrix up;  ///< +z at every foot (the default normals)

  /// Rows of the stacked foot Jacobian (3N x nv), and of xdot[6:], held by mask (3 per foot).
  void contact_rows(const Mask& mask, Rows& rows) const;
  Rows contact_rows(const Mask& mask) const;
  /// (free rows, constrained rows) of x for a contact mask, each ascending.
  void partition(const Mask& mask, Rows& free, Rows& constrained) const;
};

/// The Delassus factorisation of one contact set (CartesianSystem.contact_factor's tuple).
struct ContactFactor {
  Rows rows;                  ///< rows of the stacked foot Jacobian held by the mask
  Matrix J_c;                 ///< those rows of J (3 n_c x nv)
  Matrix M_inverse_J_cT;      ///< M^-1 J_c^T (nv x 3 n_c)
  Matrix delassus;            ///< G_c = J_c M^-1 J_c^T
  Eigen::LLT<Matrix> factor;  ///< Cholesky factor of G_c
};

/// Raise SingularJacobianError (leg name, sigma_min, tolerance; the reference's message) for the
/// first leg block whose smallest singular value is below the layout's tolerance
/// (LeggedRobot.check_legs_regular).
void check_legs_regular(const Layout& layout, const std::vector<Matrix3>& leg_jacobians);

/// J_ii^-1 of every leg (LeggedRobot.leg_jacobian_inverses): throws SingularJacobianError.
void leg_jacobian_inverses(const Layout& layout, const ModelTerms& terms, std::vector<Matrix3>& inverses);

/// The factorisations of one state, shared by dynamics, impacts and projection
/// (cartesian.CartesianSystem). Construct once per robot; reset() at every state (the
/// buffers, and the per-contact-set caches, keep their sizes: no allocation in steady state).
/// The terms passed to reset() must outlive the system's use at that state.
class CartesianSystem {
 public:
  /// structured_mass: M^-1 by legs-first block elimination when M's legs are independent
  /// (sim/physics/mass_factor.hpp); false: the dense Cholesky, as the reference.
  explicit CartesianSystem(const Layout& layout, bool structured_mass = true);

  /// Point the system at a new state and drop the old factorisations. with_inertia: exact
  /// dynamics (checks the legs are regular, Lambda available); false: thesis dynamics, which
  /// builds J^-1 at once. Throws SingularJacobianError.
  void reset(const ModelTerms& terms, bool with_inertia = true);

  const Layout& layout() const { return *layout_; }
  const ModelTerms& terms() const { return *terms_; }
  bool with_inertia() const { return with_inertia_; }
  /// Stacked foot Jacobians (3N x nv): the rows of J below the body block.
  const Matrix& foot_jacobian() const { return terms_->foot_jacobians; }

  /// M^-1 rhs by Cholesky (factor computed once per state). Throws SolverError
  /// ("mass matrix is not positive definite (LAPACK dpotrf info k)").
  Vector solve_mass(const Vector& rhs);
  /// M^-1 rhs, in place, for a vector or a matrix of right-hand sides.
  void solve_mass_in_place(Eigen::Ref<Matrix> rhs);
  void solve_mass_in_place(Eigen::Ref<Vector> rhs);

  /// (rows, J_c, M^-1 J_c^T, Cholesky of G_c) of a contact set, cached per mask at this
  /// state. Throws SolverError ("Delassus matrix is not positive definite (LAPACK dpotrf info k)").
  const ContactFactor& contact_factor(const Mask& mask);
  /// G_c^-1 rhs from the factor of contact_factor.
  Vector solve_delassus(const ContactFactor& factor, const Vector& rhs) const;

  /// J^-1 of (3.5), nv x nv (built on first use at this state). Throws SingularJacobianError.
  const Matrix& J_inverse();
  /// Lambda = J^-T M J^-1 (built on first use). Throws InvalidInputError if !with_inertia()
  /// (the reference returns None there).
  const Matrix& Lambda();

  /// xdot = J v (3.5).
  Vector cartesian_velocity(const Vector& v) const;
  void cartesian_velocity(const Vector& v, Vector& xdot) const;

 private:
  const Layout* layout_;
  const ModelTerms* terms_ = nullptr;
  bool with_inertia_ = true;
  MassFactor mass_factor_;
  bool mass_factored_ = false;
  Matrix J_inverse_;
  bool J_inverse_built_ = false;
  Matrix Lambda_;
  bool Lambda_built_ = false;
  std::vector<Matrix3> leg_inverses_;
  std::vector<ContactFactor> contacts_;            // indexed by mask_bits
  std::vector<std::uint64_t> contact_generation_;  // valid when == generation_
  std::uint64_t generation_ = 1;
};

/// xddot (3.6) for vdot = a: the body twist rate, then J a + Jdot v on the feet (drift is
/// Jdot v of the feet, 3N), exactly zero on the rows held by the (sticking) contacts.
void cartesian_acceleration(const CartesianSystem& system, const Vector& a, VectorRef drift, const Rows& rows,
                            Vector& xddot);
Vector cartesian_acceleration(const CartesianSystem& system, const Vector& a, VectorRef drift, const Rows& rows);

/// An (N, 3) array holding values (3 per foot in mask, in order) and zeros elsewhere.
FootMatrix scatter_feet(const Mask& mask, const Vector& values);

}  // namespace stickinsect
