// Python twin: sim/physics/unilateral.py.
// The unilateral contact set: the ground pushes and never pulls (sim/physics/unilateral.py).
// A held foot whose normal force (or impulse) would pull is released; a released foot whose
// normal motion would go into the ground is held again, until neither happens.
#pragma once

#include <cmath>
#include <utility>
#include <vector>

#include "sim/physics/cartesian.hpp"

namespace stickinsect {

/// Normal forces below -FORCE_TOLERANCE * m g count as pulling (exact dynamics).
constexpr double FORCE_TOLERANCE = 1e-9;
/// Normal accelerations below -ACCELERATION_TOLERANCE * g count as penetrating.
constexpr double ACCELERATION_TOLERANCE = 1e-9;
/// Post-impact normal velocities below this (m/s) count as penetrating.
constexpr double VELOCITY_TOLERANCE = 1e-9;

/// Row k of a . b summed as numpy's einsum("ki,ki->k") does for 3 columns: (a0 b0 + a2 b2) + a1 b1
/// (measured on numpy 2.4; the same order makes degenerate cases, a tangential part that is
/// exactly zero, come out the same).
inline double einsum_dot(const FootMatrix& a, const FootMatrix& b, Eigen::Index k) {
  return (a(k, 0) * b(k, 0) + a(k, 2) * b(k, 2)) + a(k, 1) * b(k, 1);
}
/// |row k| as numpy.linalg.norm(axis=1) sums it: sqrt((x0^2 + x1^2) + x2^2).
inline double row_norm(const FootMatrix& a, Eigen::Index k) {
  return std::sqrt((a(k, 0) * a(k, 0) + a(k, 1) * a(k, 1)) + a(k, 2) * a(k, 2));
}

/// Per-foot dot products n_k . f_k (N), in einsum's order.
Vector normal_components(const FootMatrix& vectors, const FootMatrix& normals);

/// What a solve of one contact set returns to the active-set loops: the per-foot force (or
/// impulse) and motion (acceleration or velocity), N x 3, with the caller's payload.
template <class Payload>
struct SetSolution {
  FootMatrix force;
  FootMatrix motion;
  Payload payload;
};

/// Unilateral contact set (unilateral.active_set): no held foot pulls, no released foot
/// penetrates. solve(mask, SetSolution<Payload>& out) fills out. Drops the held foot with the
/// most negative normal force, else re-admits the released candidate with the most negative
/// normal motion, until neither exists; on revisiting a set returns, of the sets solved, the
/// one with the least pulling, then the least penetration (first in order on ties).
/// Returns (final mask, its solution).
template <class Payload, class Solve>
std::pair<Mask, SetSolution<Payload>> active_set(const Mask& candidates, Solve&& solve, const FootMatrix& normals,
                                                 double force_tolerance, double motion_tolerance) {
  const int n = static_cast<int>(candidates.size());
  struct Seen {
    std::uint32_t key;
    double merit_force, merit_motion;
    Mask active;
    SetSolution<Payload> solution;
  };
  std::vector<Seen> seen;
  Mask active = candidates;
  SetSolution<Payload> solution;
  auto visited = [&seen](std::uint32_t key) {
    for (const auto& entry : seen)
      if (entry.key == key) return true;
    return false;
  };
  while (!visited(mask_bits(active))) {
    solve(active, solution);
    int most_pulling = -1, most_penetrating = -1;
    double pull_sum = 0.0, penetration_sum = 0.0, least_force = 0.0, least_motion = 0.0;
    for (int k = 0; k < n; ++k) {
      const double normal_force = einsum_dot(solution.force, normals, k);
      const double normal_motion = einsum_dot(solution.motion, normals, k);
      if (active[k] && normal_force < -force_tolerance) {
        pull_sum += normal_force;
        if (most_pulling < 0 || normal_force < least_force) most_pulling = k, least_force = normal_force;
      }
      if (candidates[k] && !active[k] && normal_motion < -motion_tolerance) {
        penetration_sum += normal_motion;
        if (most_penetrating < 0 || normal_motion < least_motion) most_penetrating = k, least_motion = normal_motion;
      }
    }
    if (most_pulling < 0 && most_penetrating < 0) return {std::move(active), std::move(solution)};
    seen.push_back(Seen{mask_bits(active), -pull_sum, -penetration_sum, active, solution});
    if (most_pulling >= 0)
      active[most_pulling] = false;
    else
      active[most_penetrating] = true;
  }
  const Seen* best = &seen.front();
  for (const auto& entry : seen)
    if (entry.merit_force < best->merit_force ||
        (entry.merit_force == best->merit_force && entry.merit_motion < best->merit_motion))
      best = &entry;
  return {best->active, best->solution};
}

}  // namespace stickinsect
