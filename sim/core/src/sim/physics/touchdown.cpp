// Touchdown location (sim/physics/touchdown.py), the same tests and arithmetic in the same order.
#include "sim/physics/touchdown.hpp"

#include "common/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stickinsect {

Scheme check_scheme(const std::string& scheme) {
  if (scheme == "euler") return Scheme::euler;
  if (scheme == "semi_implicit") return Scheme::semi_implicit;
  throw InvalidInputError("scheme must be one of ('euler', 'semi_implicit'), got '" + scheme + "'");
}

const FootMatrix* ground_normals(const Terrain& ground, const FootMatrix& feet, FootMatrix& out) {
  if (ground.is_flat()) return nullptr;
  ground.normals(feet, out);
  return &out;
}

void along_normals(const FootMatrix& vectors, const FootMatrix* normals, Vector& out) {
  const Eigen::Index n = vectors.rows();
  out.resize(n);
  if (normals == nullptr) {
    out = vectors.col(2);
    return;
  }
  for (Eigen::Index k = 0; k < n; ++k)
    out[k] = numpy_row_dot(vectors(k, 0), vectors(k, 1), vectors(k, 2), (*normals)(k, 0), (*normals)(k, 1),
                           (*normals)(k, 2));
}

double first_root(double c0, double c1, double c2, double horizon) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (c0 + horizon * (c1 + horizon * c2) > 0.0) {
    // No sign change at the end; a double crossing inside needs a minimum below zero.
    if (c2 <= 0.0) return inf;
    const double vertex = -c1 / (2.0 * c2);
    if (!(0.0 < vertex && vertex < horizon) || c0 + vertex * (c1 + vertex * c2) > 0.0) return inf;
    horizon = vertex;
  }
  if (std::abs(c2) < 1e-300) return c1 < 0.0 ? -c0 / c1 : inf;
  const double discriminant = std::max(c1 * c1 - 4.0 * c2 * c0, 0.0);
  const double root_disc = std::sqrt(discriminant);
  // Numerically stable roots: q = -(c1 + sign(c1) sqrt(D)) / 2.
  const double qq = -0.5 * (c1 + std::copysign(root_disc, c1));
  const double roots[2] = {c2 != 0.0 ? qq / c2 : inf, qq != 0.0 ? c0 / qq : inf};
  double best = inf;
  bool inside = false;
  for (double r : roots)
    if (r > 0.0 && r <= horizon * (1.0 + 1e-12)) {
      best = inside ? std::min(best, r) : r;
      inside = true;
    }
  return inside ? best : horizon;
}

bool locate_touchdown(const ModelTerms& terms, const Vector& cartesian_acceleration, const Mask& free, double horizon,
                      const Terrain& ground, Scheme scheme, double tolerance, double& time, Mask& which,
                      TouchdownWorkspace& ws) {
  time = horizon;
  const int n = static_cast<int>(free.size());
  if (std::find(free.begin(), free.end(), true) == free.end()) return false;
  const FootMatrix& feet = terms.foot_positions;
  const FootMatrix* normals = ground_normals(ground, feet, ws.normals);
  ground.clearances(feet, ws.clearance);
  const auto accelerations = Eigen::Map<const FootMatrix>(cartesian_acceleration.data() + 6, n, 3);
  ws.velocity.resize(n);
  ws.drift.resize(n);
  ws.total.resize(n);
  if (normals == nullptr) {
    // Flat ground: normal components are the z components (no scaling).
    for (int k = 0; k < n; ++k) ws.velocity[k] = terms.foot_jacobians.row(3 * k + 2).dot(terms.v);
    ws.drift = terms.foot_drift.col(2);
    ws.total = accelerations.col(2);
  } else {
    ws.stacked.noalias() = terms.foot_jacobians * terms.v;
    ws.velocities = Eigen::Map<const FootMatrix>(ws.stacked.data(), n, 3);
    for (int k = 0; k < n; ++k) {
      const auto normal = normals->row(k);
      const double scale = normal[2];
      ws.velocity[k] = numpy_row_dot(ws.velocities(k, 0), ws.velocities(k, 1), ws.velocities(k, 2), normal[0],
                                     normal[1], normal[2]) /
                       scale;
      ws.drift[k] = numpy_row_dot(terms.foot_drift(k, 0), terms.foot_drift(k, 1), terms.foot_drift(k, 2), normal[0],
                                  normal[1], normal[2]) /
                    scale;
      ws.total[k] = numpy_row_dot(accelerations(k, 0), accelerations(k, 1), accelerations(k, 2), normal[0], normal[1],
                                  normal[2]) /
                    scale;
    }
  }
  double best = horizon;
  bool found = false;
  for (int k = 0; k < n; ++k) {
    const double c0 = ws.clearance[k], c1 = ws.velocity[k];
    const double c2 = scheme == Scheme::euler ? 0.5 * ws.drift[k] : ws.total[k] - 0.5 * ws.drift[k];
    if (!free[k] || c0 <= tolerance || c0 + horizon * (std::min(c1, 0.0) + horizon * std::min(c2, 0.0)) > 0.0) continue;
    const double s = first_root(c0, c1, c2, horizon);
    if (s < best || (s == best && found)) {
      if (s < best) which.assign(n, false);
      best = s;
      which[k] = true;
      found = true;
    }
  }
  if (!found) return false;
  time = best;
  return true;
}

}  // namespace stickinsect
