// Binding of rigid contact dynamics, friction and impacts (sim/physics/rigid.py, cartesian.py,
// unilateral.py, friction.py, impacts.py): thin test bindings, numpy arrays in and out.
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <climits>
#include <memory>

#include "bind/arrays.hpp"
#include "bind/bindings.hpp"
#include "common/errors.hpp"
#include "sim/physics/cartesian.hpp"
#include "sim/physics/friction.hpp"
#include "sim/physics/impacts.hpp"
#include "sim/physics/inputs.hpp"
#include "sim/physics/rigid.hpp"
#include "sim/physics/unilateral.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace stickinsect {

namespace {

/// A mask argument that may be None (size ANY: the core's function checks it, with the reference's message).
std::optional<Mask> optional_mask(nb::handle value, const char* name, long size = ANY) {
  return optional_argument(value, mask_argument, name, size);
}
std::optional<FootMatrix> optional_feet(nb::handle value, const char* name, long rows = ANY) {
  return optional_argument(value, feet_argument, name, rows);
}

nb::object rows_array(const std::vector<int>& rows) {
  nb::list items;
  for (int row : rows) items.append(row);
  return nb::module_::import_("numpy").attr("array")(items, "dtype"_a = "int64");
}

template <typename T>
const T* pointer(const std::optional<T>& value) {
  return value ? &*value : nullptr;
}

/// The sliding set, slip directions and new slips of a result with friction; None without.
template <typename Result>
void add_friction_fields(const Result& result, nb::dict& out) {
  if (result.has_friction) {
    out["sliding"] = mask_array(result.sliding);
    out["slip_directions"] = result.slip_directions;
    out["slipped"] = mask_array(result.slipped);
  } else {
    out["sliding"] = out["slip_directions"] = out["slipped"] = nb::none();
  }
}

nb::dict dynamics_dict(const ContactDynamicsResult& result) {
  nb::dict out;
  out["a"] = result.a;
  out["forces"] = result.forces;
  out["in_contact"] = mask_array(result.in_contact);
  out["released"] = mask_array(result.released);
  out["cartesian_acceleration"] = result.cartesian_acceleration;
  out["unbalanced_force"] = result.unbalanced_force;
  add_friction_fields(result, out);
  return out;
}

nb::dict impact_dict(const ImpactResult& result) {
  nb::dict out;
  out["v"] = result.v;
  out["impulses"] = result.impulses;
  out["in_contact"] = mask_array(result.in_contact);
  out["released"] = mask_array(result.released);
  add_friction_fields(result, out);
  return out;
}

/// A robot's layout, one cartesian system and the model terms at the state last set (for tests).
struct ContactCore {
  ContactCore(const Robot& robot_, std::vector<std::string> leg_names, bool structured_mass)
      : robot(&robot_), layout(robot_, std::move(leg_names)), system(layout, structured_mass), data(robot_) {}
  const Robot* robot;
  Layout layout;
  CartesianSystem system;
  ModelData data;
  ModelTerms terms;
  bool has_state = false;
  bool has_system = false;  ///< the system was reset at some state (its factors exist)

  void set_state(const Vector& q, const Vector& v) {
    compute_terms(*robot, data, q, v, terms);
    has_state = true;
  }
  CartesianSystem& at_state(std::optional<bool> with_inertia) {
    if (!has_state) throw InvalidInputError("set_state(q, v) first");
    if (with_inertia) {
      system.reset(terms, *with_inertia);
      has_system = true;
    }
    return system;
  }
  /// The system as last reset (by reset, contact_dynamics or impact): its factors must exist.
  CartesianSystem& as_reset() {
    at_state(std::nullopt);
    if (!has_system) throw InvalidInputError("reset() first: the cartesian system is not set up");
    return system;
  }
};

// Python callable solve(mask) -> (force (N, 3), motion (N, 3), payload): the loops' test hook.
// Its answer is checked as an argument would be: the loops index force and motion by foot.
struct PythonSolve {
  nb::object function;
  void operator()(const Mask& active, SetSolution<nb::object>& out) const {
    take(function(mask_array(active)), static_cast<long>(active.size()), out);
  }
  void operator()(const Mask& active, const Mask& slide, const FootMatrix& directions,
                  SetSolution<nb::object>& out) const {
    take(function(mask_array(active), mask_array(slide), directions), static_cast<long>(active.size()), out);
  }
  static void take(nb::handle answer, long n, SetSolution<nb::object>& out) {
    if (!nb::isinstance<nb::tuple>(answer) || nb::len(answer) != 3)
      throw InvalidInputError("solve must return a tuple (force, motion, payload), got " +
                              std::string(nb::type_name(answer.type()).c_str()));
    out.force = feet_argument(answer[0], "solve's force", n);
    out.motion = feet_argument(answer[1], "solve's motion", n);
    out.payload = nb::borrow(answer[2]);
  }
};

}  // namespace

void bind_contact(nb::module_& m) {
  m.def(
      "check_dynamics",
      [](const std::string& d) { return std::string(check_dynamics(d) == Dynamics::exact ? "exact" : "thesis"); },
      "dynamics"_a);
  m.def("check_friction", &check_friction, "mu"_a.none());
  m.def(
      "check_friction_dynamics",
      [](std::optional<double> mu, const std::string& d) { return check_friction_dynamics(mu, check_dynamics(d)); },
      "mu"_a.none(), "dynamics"_a);
  m.def(
      "check_torque",
      [](long nv, nb::handle tau) {
        // tau[:6] is read: the body's six rows come first in any robot of the core.
        return check_torque(static_cast<int>(count_argument(nv, "nv", 6, INT_MAX)), vector_argument(tau, "tau", ANY));
      },
      "nv"_a, "tau"_a);
  m.def(
      "check_contact_mask",
      [](long n, nb::handle mask) {
        return mask_array(check_contact_mask(static_cast<int>(count_argument(n, "n_feet", 0, MAX_FEET)),
                                             mask_argument(mask, "in_contact")));
      },
      "n_feet"_a, "in_contact"_a);
  m.def("tangential_parts", on_paired_feet(&tangential_parts, "vectors", "normals"), "vectors"_a, "normals"_a);
  m.def(
      "outside_cone",
      [](nb::handle forces, nb::handle normals, double mu, nb::handle held) {
        const FootMatrix f = feet_argument(forces, "forces");
        return mask_array(
            outside_cone(f, feet_argument(normals, "normals", f.rows()), mu, mask_argument(held, "held", f.rows())));
      },
      "forces"_a, "normals"_a, "mu"_a, "held"_a);
  m.def("unit_tangential", on_paired_feet(&unit_tangential, "forces", "normals"), "forces"_a, "normals"_a);
  m.def(
      "solve_mixed",
      [](nb::handle A, nb::handle rhs) {
        const Vector b = vector_argument(rhs, "rhs", ANY);
        return solve_mixed(matrix_argument(A, "A", b.size(), b.size()), b);
      },
      "A"_a, "rhs"_a);
  m.def(
      "active_set",
      [](nb::handle candidates, nb::object solve, nb::handle normals, double force_tolerance, double motion_tolerance) {
        const Mask mask = mask_argument(candidates, "candidates");
        const long n = count_argument(static_cast<long>(mask.size()), "the number of feet", 0, MAX_FEET);
        const FootMatrix facing = feet_argument(normals, "normals", n);
        auto [final_set, solution] =
            active_set<nb::object>(mask, PythonSolve{solve}, facing, force_tolerance, motion_tolerance);
        return nb::make_tuple(mask_array(final_set), solution.payload);
      },
      "candidates"_a, "solve"_a, "normals"_a, "force_tolerance"_a, "motion_tolerance"_a,
      "unilateral.active_set with a Python solve(mask) -> (force, motion, payload).");
  m.def(
      "frictional_active_set",
      [](nb::handle mask, nb::handle sliding, nb::handle directions, nb::handle normals, double mu, nb::object solve,
         double force_tolerance, double motion_tolerance, bool unilateral, nb::handle may_slip) {
        const Mask held = mask_argument(mask, "mask");
        const long n = count_argument(static_cast<long>(held.size()), "the number of feet", 0, MAX_FEET);
        const std::optional<Mask> may = optional_mask(may_slip, "may_slip", n);
        auto set = frictional_active_set<nb::object>(held, mask_argument(sliding, "sliding", n),
                                                     feet_argument(directions, "directions", n),
                                                     feet_argument(normals, "normals", n), mu, PythonSolve{solve},
                                                     force_tolerance, motion_tolerance, unilateral, pointer(may));
        return nb::make_tuple(mask_array(set.final), set.solution.payload, mask_array(set.slide), set.directions);
      },
      "mask"_a, "sliding"_a, "directions"_a, "normals"_a, "mu"_a, "solve"_a, "force_tolerance"_a, "motion_tolerance"_a,
      "unilateral"_a, "may_slip"_a = nb::none(),
      "friction.frictional_active_set with a Python solve(active, slide, directions) -> (force, motion, payload).");

  nb::class_<ContactCore>(m, "ContactCore",
                          "A robot's contact Layout, one CartesianSystem and the model terms at a state (tests).")
      .def(nb::init<const Robot&, std::vector<std::string>, bool>(), "robot"_a,
           "leg_names"_a = std::vector<std::string>{}, "structured_mass"_a = true, nb::keep_alive<1, 2>())
      .def_prop_ro("weight", [](const ContactCore& c) { return c.layout.weight; })
      .def_prop_ro("gravity", [](const ContactCore& c) { return c.layout.gravity; })
      .def_prop_ro("leg_names", [](const ContactCore& c) { return c.layout.leg_names; })
      .def(
          "set_state",
          [](ContactCore& c, nb::handle q, nb::handle v) {
            c.set_state(vector_argument(q, "q", c.robot->nq), vector_argument(v, "v", c.robot->nv));
          },
          "q"_a, "v"_a, "Model terms at (q, v) (compute_terms).")
      .def(
          "reset", [](ContactCore& c, bool with_inertia) { c.at_state(with_inertia); }, "with_inertia"_a = true,
          "CartesianSystem.reset at the current terms.")
      .def(
          "contact_dynamics",
          [](ContactCore& c, nb::handle tau, nb::handle in_contact, const std::string& dynamics, bool unilateral,
             nb::handle normals, std::optional<double> friction, nb::handle sliding, nb::handle slip_directions) {
            c.at_state(std::nullopt);
            const long n = c.layout.n_feet;  // the masks' and normals' sizes the function checks itself
            const std::optional<Mask> slide = optional_mask(sliding, "sliding");
            const std::optional<FootMatrix> facing = optional_feet(normals, "normals");
            const std::optional<FootMatrix> directions = optional_feet(slip_directions, "slip_directions", n);
            nb::dict out = dynamics_dict(contact_dynamics(
                c.system, c.terms, vector_argument(tau, "tau", ANY), mask_argument(in_contact, "in_contact"), dynamics,
                unilateral, pointer(facing), friction, pointer(slide), pointer(directions)));
            c.has_system = true;  // reset at the state by the dynamics
            return out;
          },
          "tau"_a, "in_contact"_a, "dynamics"_a = "exact", "unilateral"_a = true, "normals"_a = nb::none(),
          "friction"_a = nb::none(), "sliding"_a = nb::none(), "slip_directions"_a = nb::none(),
          "rigid.contact_dynamics at the current state: a dict of the ContactDynamicsResult's members.")
      .def(
          "impact",
          [](ContactCore& c, nb::handle in_contact, const std::string& dynamics, bool unilateral, nb::handle normals,
             std::optional<double> friction, nb::handle sliding, nb::handle slip_directions, nb::handle may_slip) {
            c.at_state(std::nullopt);
            const long n = c.layout.n_feet;
            const std::optional<Mask> slide = optional_mask(sliding, "sliding", n);
            const std::optional<Mask> may = optional_mask(may_slip, "may_slip");
            const std::optional<FootMatrix> facing = optional_feet(normals, "normals");
            const std::optional<FootMatrix> directions = optional_feet(slip_directions, "slip_directions", n);
            nb::dict out =
                impact_dict(impact(c.system, c.terms, mask_argument(in_contact, "in_contact"), dynamics, unilateral,
                                   pointer(facing), friction, pointer(slide), pointer(directions), pointer(may)));
            c.has_system = true;  // reset at the state by the impact
            return out;
          },
          "in_contact"_a, "dynamics"_a = "exact", "unilateral"_a = true, "normals"_a = nb::none(),
          "friction"_a = nb::none(), "sliding"_a = nb::none(), "slip_directions"_a = nb::none(),
          "may_slip"_a = nb::none(), "impacts.impact at the current state (pre-impact v = the state's v).")
      .def(
          "project_velocity",
          [](ContactCore& c, nb::handle v, nb::handle in_contact, nb::handle target, const std::string& dynamics,
             nb::handle sliding, nb::handle normals) {
            CartesianSystem& s = c.as_reset();
            const long n = c.layout.n_feet;
            const std::optional<Mask> slide = optional_mask(sliding, "sliding", n);
            const std::optional<FootMatrix> facing = optional_feet(normals, "normals", n);
            return project_velocity(s, vector_argument(v, "v", c.layout.nv), mask_argument(in_contact, "in_contact", n),
                                    feet_argument(target, "target_foot_velocities", n), check_dynamics(dynamics),
                                    pointer(slide), pointer(facing));
          },
          "v"_a, "in_contact"_a, "target_foot_velocities"_a, "dynamics"_a = "exact", "sliding"_a = nb::none(),
          "normals"_a = nb::none(), "impacts.project_velocity with the system as last reset.")
      .def("J_inverse", [](ContactCore& c) { return Matrix(c.as_reset().J_inverse()); })
      .def("Lambda", [](ContactCore& c) { return Matrix(c.as_reset().Lambda()); })
      .def(
          "solve_mass",
          [](ContactCore& c, nb::handle rhs) {
            return c.as_reset().solve_mass(vector_argument(rhs, "rhs", c.layout.nv));
          },
          "rhs"_a)
      .def(
          "cartesian_velocity",
          [](ContactCore& c, nb::handle v) {
            return c.as_reset().cartesian_velocity(vector_argument(v, "v", c.layout.nv));
          },
          "v"_a)
      .def(
          "cartesian_acceleration",
          [](ContactCore& c, nb::handle a, nb::handle mask) {
            CartesianSystem& s = c.as_reset();
            const Vector drift = Eigen::Map<const Vector>(c.terms.foot_drift.data(), c.terms.foot_drift.size());
            return cartesian_acceleration(s, vector_argument(a, "a", c.layout.nv), drift,
                                          s.layout().contact_rows(mask_argument(mask, "mask", c.layout.n_feet)));
          },
          "a"_a, "mask"_a)
      .def(
          "contact_factor",
          [](ContactCore& c, nb::handle mask) {
            CartesianSystem& s = c.as_reset();
            const ContactFactor& f = s.contact_factor(mask_argument(mask, "mask", c.layout.n_feet));
            nb::dict out;
            out["rows"] = rows_array(f.rows);
            out["J_c"] = f.J_c;
            out["M_inverse_J_cT"] = f.M_inverse_J_cT;
            out["delassus"] = f.delassus;
            out["factor"] = Matrix(f.factor.matrixL());
            return out;
          },
          "mask"_a)
      .def(
          "velocity_jump",
          [](ContactCore& c, nb::handle v, nb::handle mask, nb::handle target) {
            CartesianSystem& s = c.as_reset();
            const Mask held = mask_argument(mask, "mask", c.layout.n_feet);
            const std::optional<Vector> values = optional_argument(target, vector_argument, "target", 3L * count(held));
            Vector v_after, impulses;
            velocity_jump(s, vector_argument(v, "v", c.layout.nv), held, pointer(values), v_after, impulses);
            return nb::make_tuple(v_after, impulses);
          },
          "v"_a, "mask"_a, "target"_a = nb::none())
      .def(
          "exact_solve",
          [](ContactCore& c, nb::handle a0, nb::handle mask) {
            CartesianSystem& s = c.as_reset();
            Vector a, xddot;
            FootMatrix forces;
            const Vector drift = Eigen::Map<const Vector>(c.terms.foot_drift.data(), c.terms.foot_drift.size());
            const Vector start = vector_argument(a0, "a0", c.layout.nv);
            exact_solve(s, start, drift, mask_argument(mask, "mask", c.layout.n_feet), a, xddot, forces);
            return nb::make_tuple(a, xddot, forces);
          },
          "a0"_a, "mask"_a)
      .def(
          "sliding_solve",
          [](ContactCore& c, nb::handle a0, nb::handle stick, nb::handle slide, nb::handle normals,
             nb::handle directions, double mu) {
            CartesianSystem& s = c.as_reset();
            const long n = c.layout.n_feet;
            Vector a, xddot;
            FootMatrix forces;
            const Vector drift = Eigen::Map<const Vector>(c.terms.foot_drift.data(), c.terms.foot_drift.size());
            sliding_solve(s, vector_argument(a0, "a0", c.layout.nv), drift, mask_argument(stick, "stick", n),
                          mask_argument(slide, "slide", n), feet_argument(normals, "normals", n),
                          feet_argument(directions, "directions", n), mu, a, xddot, forces);
            return nb::make_tuple(a, xddot, forces);
          },
          "a0"_a, "stick"_a, "slide"_a, "normals"_a, "directions"_a, "mu"_a)
      .def(
          "mixed_system",
          [](ContactCore& c, nb::handle stick, nb::handle slide, nb::handle normals, nb::handle directions, double mu) {
            CartesianSystem& s = c.as_reset();
            const long n = c.layout.n_feet;
            MixedSystem mixed;
            mixed_system(s, mask_argument(stick, "stick", n), mask_argument(slide, "slide", n),
                         feet_argument(normals, "normals", n), feet_argument(directions, "directions", n), mu, mixed);
            nb::dict out;
            out["rows"] = rows_array(mixed.rows);
            out["sliders"] = rows_array(mixed.sliders);
            out["C"] = mixed.C;
            out["W"] = mixed.W;
            out["M_inverse_BT"] = mixed.M_inverse_BT;
            out["A"] = mixed.A;
            return out;
          },
          "stick"_a, "slide"_a, "normals"_a, "directions"_a, "mu"_a);
}

}  // namespace stickinsect
