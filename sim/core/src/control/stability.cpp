// Static stability and the support rule (control/stability.py, control/controller.py); see control/stability.hpp.
#include "control/stability.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "common/errors.hpp"
#include "control/forces/wrench.hpp"

namespace stickinsect {

namespace {

using Point = std::array<double, 2>;

/// z of (a - o) x (b - o): > 0 when o -> a -> b turns counter-clockwise.
double cross(const Point& o, const Point& a, const Point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/// Per-thread scratch of the hull, reused from call to call (no heap allocation once grown).
struct HullScratch {
  std::vector<Eigen::Index> order;
  std::vector<Point> unique, lower, upper, hull;
};
HullScratch& scratch() {
  thread_local HullScratch instance;
  return instance;
}

/// The hull of support_polygon as points (the reference's list of tuples), in scratch().hull.
const std::vector<Point>& hull_of(const Eigen::Ref<const PlanePoints>& points) {
  HullScratch& s = scratch();
  const Eigen::Index n = points.rows();
  // Sorted by x, then y (np.lexsort is stable), repeats dropped.
  std::vector<Eigen::Index>& order = s.order;
  order.resize(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index(0));
  // Ties broken by index: the stable order, without std::stable_sort's temporary buffer.
  std::sort(order.begin(), order.end(), [&](Eigen::Index i, Eigen::Index j) {
    if (points(i, 0) != points(j, 0)) return points(i, 0) < points(j, 0);
    if (points(i, 1) != points(j, 1)) return points(i, 1) < points(j, 1);
    return i < j;
  });
  std::vector<Point>& unique = s.unique;
  std::vector<Point>& hull = s.hull;
  unique.clear();
  for (Eigen::Index i : order) {
    const Point p{points(i, 0), points(i, 1)};
    if (unique.empty() || p[0] != unique.back()[0] || p[1] != unique.back()[1]) unique.push_back(p);
  }
  hull.clear();
  if (unique.size() <= 2) {
    hull.assign(unique.begin(), unique.end());
    return hull;
  }
  auto half = [](auto begin, auto end, std::vector<Point>& chain) {
    chain.clear();
    for (auto it = begin; it != end; ++it) {
      while (chain.size() >= 2 && cross(chain[chain.size() - 2], chain.back(), *it) <= 0.0) chain.pop_back();
      chain.push_back(*it);
    }
  };
  half(unique.begin(), unique.end(), s.lower);
  half(unique.rbegin(), unique.rend(), s.upper);
  hull.assign(s.lower.begin(), s.lower.end() - 1);
  hull.insert(hull.end(), s.upper.begin(), s.upper.end() - 1);
  return hull;
}

void check_points(const Eigen::Ref<const PlanePoints>& points, const char* name) {
  if (!points.allFinite()) {
    throw NonFiniteError(std::string(name) + " holds non-finite values: " + python_nested_list(points));
  }
}

/// dist(c, [a, b]).
double segment_distance(const Point& c, const Point& a, const Point& b) {
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double length2 = ex * ex + ey * ey;
  const double ox = c[0] - a[0], oy = c[1] - a[1];
  const double t = length2 == 0.0 ? 0.0 : std::min(1.0, std::max(0.0, (ox * ex + oy * ey) / length2));
  return std::hypot(ox - t * ex, oy - t * ey);
}

/// s(c, P) for the counter-clockwise hull of support_polygon.
double margin_of_hull(const Point& c, const std::vector<Point>& hull) {
  const size_t k = hull.size();
  if (k == 0) return -std::numeric_limits<double>::infinity();
  if (k == 1) return -std::hypot(c[0] - hull[0][0], c[1] - hull[0][1]);
  if (k == 2) return -segment_distance(c, hull[0], hull[1]);
  bool inside = true;
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < k; ++i) {
    const Point& a = hull[i];
    const Point& b = hull[(i + 1) % k];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double length = std::hypot(ex, ey);
    const double signed_distance = (ex * (c[1] - a[1]) - ey * (c[0] - a[0])) / length;  // d_i
    inside = inside && signed_distance >= 0.0;
    lowest = std::min(lowest, signed_distance);
  }
  if (inside) return lowest;
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < k; ++i) nearest = std::min(nearest, segment_distance(c, hull[i], hull[(i + 1) % k]));
  return -nearest;
}

}  // namespace

PlanePoints support_polygon(const Eigen::Ref<const PlanePoints>& points_xy) {
  check_points(points_xy, "points_xy");
  const std::vector<Point>& hull = hull_of(points_xy);
  PlanePoints out(static_cast<Eigen::Index>(hull.size()), 2);
  for (size_t i = 0; i < hull.size(); ++i) {
    out(static_cast<Eigen::Index>(i), 0) = hull[i][0];
    out(static_cast<Eigen::Index>(i), 1) = hull[i][1];
  }
  return out;
}

double stability_margin(const Eigen::Vector2d& com, const Eigen::Matrix<double, -1, 2>& feet) {
  if (!com.allFinite()) {
    throw NonFiniteError("com_xy holds non-finite values: " + python_list(com));
  }
  check_points(feet, "support_points_xy");
  return margin_of_hull({com[0], com[1]}, hull_of(feet));
}

SupportRule support_rule_from_string(const std::string& rule) {
  if (rule == "stance") return SupportRule::stance;
  if (rule == "contact") return SupportRule::contact;
  if (rule == "stable") return SupportRule::stable;
  throw InvalidInputError("support_legs must be one of ('stance', 'contact', 'stable'), got '" + rule + "'");
}

Mask support_legs(SupportRule rule, const ModelTerms& terms, const Mask& in_contact, const Mask& in_stance,
                  double support_margin) {
  const size_t n = in_contact.size();
  if (in_stance.size() != n) {
    throw InvalidInputError("in_stance must have shape (" + std::to_string(n) + ",), got " +
                            python_shape(static_cast<long>(in_stance.size())));
  }
  if (rule == SupportRule::contact) return in_contact;
  Mask stance(n);
  bool all_stance = true, lifting = false;
  Eigen::Index count = 0;
  for (size_t i = 0; i < n; ++i) {
    stance[i] = in_contact[i] && in_stance[i];
    all_stance = all_stance && stance[i];
    lifting = lifting || (in_contact[i] && !stance[i]);
    count += stance[i] ? 1 : 0;
  }
  if (rule == SupportRule::stance || all_stance || !lifting) return stance;
  // "stable": feet still down after their swing began keep carrying the body while the stance
  // feet alone leave the centre of mass near or outside their polygon.
  thread_local Eigen::Matrix<double, -1, 2> feet;  // reused: no allocation once grown
  if (feet.rows() < count) feet.resize(count, 2);
  Eigen::Index row = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!stance[i]) continue;
    feet(row, 0) = terms.foot_positions(static_cast<Eigen::Index>(i), 0);
    feet(row, 1) = terms.foot_positions(static_cast<Eigen::Index>(i), 1);
    ++row;
  }
  const Eigen::Vector2d com = terms.centre_of_mass.head<2>();
  if (!com.allFinite()) throw NonFiniteError("com_xy holds non-finite values: " + python_list(com));
  const auto stance_feet = feet.topRows(count);
  check_points(stance_feet, "support_points_xy");
  const double margin = margin_of_hull({com[0], com[1]}, hull_of(stance_feet));
  return margin < support_margin ? in_contact : stance;
}

}  // namespace stickinsect
