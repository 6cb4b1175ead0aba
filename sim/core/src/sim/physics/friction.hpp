// Python twin: sim/physics/friction.py.
// Coulomb friction at the feet: the cone |f_t| <= mu f_n, sliding feet and the slip loop
// (sim/physics/friction.py). With a finite mu (exact dynamics only) a sticking foot whose
// required tangential force leaves the cone slides: only its normal motion is constrained and
// the ground's force on it lies on the cone's edge, f = f_n (n + mu d), d the unit direction of
// the friction force (opposite to the slip). The same construction serves the contact forces
// (3.7) and the impact impulses (3.8).
#pragma once

#include <cmath>
#include <optional>
#include <utility>

#include "sim/physics/cartesian.hpp"
#include "sim/physics/unilateral.hpp"

namespace stickinsect {

/// Fixed-point iterations for the slip direction of a foot that starts to slide.
constexpr int DIRECTION_ITERATIONS = 8;

/// mu checked: finite and >= 0 (nullopt: no-slip feet, the thesis's). Throws InvalidInputError
/// ("friction coefficient mu must be finite and >= 0, got -1.0").
std::optional<double> check_friction(std::optional<double> mu);

/// Per-foot components (N, 3) of vectors in the ground's tangent planes.
FootMatrix tangential_parts(const FootMatrix& vectors, const FootMatrix& normals);
/// Held feet whose force (or impulse) leaves the cone |f_t| <= mu f_n.
Mask outside_cone(const FootMatrix& forces, const FootMatrix& normals, double mu, const Mask& held);
/// Unit tangential directions (N, 3); zero rows where the tangential part is zero.
FootMatrix unit_tangential(const FootMatrix& forces, const FootMatrix& normals);

/// The constraint rows of sticking and sliding feet and their force directions
/// (friction.mixed_system's tuple): a sticking foot contributes its three rows of J to C and
/// B, a sliding foot n^T J_k to C and (n + mu d)^T J_k to B; the unknowns lam (3 per sticking
/// foot, f_n per sliding one) solve A lam = rhs with A = C M^-1 B^T (not symmetric if mu d != 0).
struct MixedSystem {
  Rows rows;                 ///< rows of the sticking feet in the stacked foot Jacobian
  std::vector<int> sliders;  ///< sliding foot indices, ascending
  Matrix C;                  ///< constrained motion rows ((3 n_stick + n_slide) x nv)
  FootMatrix W;              ///< n + mu d per slider (n_slide x 3)
  Matrix M_inverse_BT;       ///< M^-1 B^T (nv x (3 n_stick + n_slide))
  Matrix A;                  ///< C M^-1 B^T
};
/// Fills out with the mixed system of the sticking (stick) and sliding (slide) feet, sliders
/// pushing along -directions with mu (friction.mixed_system).
void mixed_system(CartesianSystem& system, const Mask& stick, const Mask& slide, const FootMatrix& normals,
                  const FootMatrix& directions, double mu, MixedSystem& out);

/// A^-1 rhs (LU with partial pivoting, as numpy.linalg.solve). Throws SolverError
/// ("contact system with sliding feet is singular: Singular matrix") on an exactly zero pivot.
Vector solve_mixed(const Matrix& A, const Vector& rhs);

/// Per-foot forces (N, 3) from the unknowns of mixed_system.
FootMatrix mixed_forces(int n_feet, const Rows& rows, const std::vector<int>& sliders, const FootMatrix& W,
                        const Vector& lam);

/// (vdot, xddot, forces) as exact_solve, with the feet of slide sliding (friction.sliding_solve).
void sliding_solve(CartesianSystem& system, const Vector& a0, VectorRef drift, const Mask& stick, const Mask& slide,
                   const FootMatrix& normals, const FootMatrix& directions, double mu, Vector& a, Vector& xddot,
                   FootMatrix& forces);

/// (sliding feet within mask, slip directions (N, 3) with NaN read as zero) (friction.friction_state);
/// nullptr: none sliding, zero directions.
void friction_state(const Mask& mask, const Mask* sliding, const FootMatrix* directions, Mask& sliding_out,
                    FootMatrix& directions_out);

/// The outcome of frictional_active_set: the final contact set, its solution, the sliding feet
/// and their friction directions (zero rows for the others).
template <class Payload>
struct FrictionalSet {
  Mask final;
  SetSolution<Payload> solution;
  Mask slide;
  FootMatrix directions;
};

/// Unilateral contact with Coulomb friction: the outer loop of slip (friction.frictional_active_set).
/// solve(active, slide, directions, SetSolution<Payload>& out); the solution's force is the
/// per-foot force (or impulse) the cone is applied to. The unilateral loop runs with the current
/// sliding set; a held sticking foot whose force leaves the cone then starts to slide, with d
/// the direction of its required tangential force, iterated to minus the direction of its
/// tangential motion (maximum dissipation) for feet that start to slide; at most N + 1 rounds.
/// may_slip (nullptr: all) limits which held feet the cone is applied to.
template <class Payload, class Solve>
FrictionalSet<Payload> frictional_active_set(const Mask& mask, const Mask& sliding, const FootMatrix& directions_in,
                                             const FootMatrix& normals, double mu, Solve&& solve,
                                             double force_tolerance, double motion_tolerance, bool unilateral,
                                             const Mask* may_slip_in = nullptr);

// ---------------------------------------------------------------------------- template body
template <class Payload, class Solve>
FrictionalSet<Payload> frictional_active_set(const Mask& mask, const Mask& sliding, const FootMatrix& directions_in,
                                             const FootMatrix& normals, double mu, Solve&& solve,
                                             double force_tolerance, double motion_tolerance, bool unilateral,
                                             const Mask* may_slip_in) {
  const int n = static_cast<int>(mask.size());
  Mask may_slip = mask;
  if (may_slip_in != nullptr)
    for (int k = 0; k < n; ++k) may_slip[k] = (*may_slip_in)[k] && mask[k];
  Mask initially_sliding(n);
  for (int k = 0; k < n; ++k) initially_sliding[k] = sliding[k] && mask[k];
  FrictionalSet<Payload> out;
  out.slide = initially_sliding;
  out.directions = directions_in;
  Mask& slide = out.slide;
  FootMatrix& directions = out.directions;
  const bool any_held = count(mask) > 0;

  // solve_set: the unilateral loop (or the whole mask held) with the current sliding set.
  auto solve_set = [&](const Mask& sliding_now) {
    auto solve_active = [&](const Mask& active, SetSolution<Payload>& solution) {
      Mask held_sliding(n);
      for (int k = 0; k < n; ++k) held_sliding[k] = sliding_now[k] && active[k];
      solve(active, held_sliding, directions, solution);
    };
    if (unilateral && any_held) {
      auto [final_set, solution] = active_set<Payload>(mask, solve_active, normals, force_tolerance, motion_tolerance);
      out.final = std::move(final_set);
      out.solution = std::move(solution);
    } else {
      out.final = mask;
      solve_active(mask, out.solution);
    }
  };

  Mask starting(n), turned(n), candidates(n), leaving(n);
  for (int round = 0; round < n + 1; ++round) {
    solve_set(slide);
    bool any_starting = false;
    for (int k = 0; k < n; ++k) {
      starting[k] = slide[k] && !initially_sliding[k] && out.final[k];
      any_starting |= starting[k];
    }
    // A foot that starts to slide slides against its friction force: iterate d to minus the
    // direction of its tangential acceleration (maximum dissipation).
    for (int iteration = 0; iteration < (any_starting ? DIRECTION_ITERATIONS : 0); ++iteration) {
      const FootMatrix slip = -unit_tangential(out.solution.motion, normals);
      bool any_turned = false;
      for (int k = 0; k < n; ++k) {
        const double along = einsum_dot(slip, directions, k);
        const double norm = row_norm(slip, k);
        turned[k] = starting[k] && along < 1.0 - 1e-6 && norm > 0.0;
        any_turned |= turned[k];
      }
      if (!any_turned) break;
      for (int k = 0; k < n; ++k)
        if (turned[k]) directions.row(k) = slip.row(k);
      solve_set(slide);
      for (int k = 0; k < n; ++k) starting[k] = starting[k] && out.final[k];
    }
    for (int k = 0; k < n; ++k) candidates[k] = out.final[k] && may_slip[k] && !slide[k];
    leaving = outside_cone(out.solution.force, normals, mu, candidates);
    if (count(leaving) == 0) break;
    const FootMatrix required = unit_tangential(out.solution.force, normals);
    for (int k = 0; k < n; ++k)
      if (leaving[k]) {
        directions.row(k) = required.row(k);
        slide[k] = true;
      }
  }
  for (int k = 0; k < n; ++k) {
    slide[k] = slide[k] && out.final[k];
    if (!slide[k]) directions.row(k).setZero();
  }
  return out;
}

}  // namespace stickinsect
