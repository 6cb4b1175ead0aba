// Binding of rigid contact dynamics, friction and impacts (sim/physics/rigid.py, cartesian.py,
// unilateral.py, friction.py, impacts.py): thin test bindings, numpy arrays in and out.
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <memory>

#include "bind_arrays.hpp"
#include "bindings.hpp"
#include "cartesian.hpp"
#include "contact_dynamics.hpp"
#include "contact_inputs.hpp"
#include "errors.hpp"
#include "friction.hpp"
#include "impacts.hpp"
#include "unilateral.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace stickinsect {

namespace {

std::optional<Mask> to_optional_mask(const nb::object& sequence) {
  if (sequence.is_none()) return std::nullopt;
  return truthy_mask(sequence);
}

nb::object rows_array(const std::vector<int>& rows) {
  nb::list items;
  for (int row : rows) items.append(row);
  return nb::module_::import_("numpy").attr("array")(items, "dtype"_a = "int64");
}

const FootMatrix* pointer(const std::optional<FootMatrix>& matrix) { return matrix ? &*matrix : nullptr; }
const Mask* pointer(const std::optional<Mask>& mask) { return mask ? &*mask : nullptr; }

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

  void set_state(const Vector& q, const Vector& v) {
    compute_terms(*robot, data, q, v, terms);
    has_state = true;
  }
  CartesianSystem& at_state(std::optional<bool> with_inertia) {
    if (!has_state) throw InvalidInputError("set_state(q, v) first");
    if (with_inertia) system.reset(terms, *with_inertia);
    return system;
  }
};

// Python callable solve(mask) -> (force (N, 3), motion (N, 3), payload): the loops' test hook.
struct PythonSolve {
  nb::object function;
  void operator()(const Mask& active, SetSolution<nb::object>& out) const {
    nb::tuple answer = nb::cast<nb::tuple>(function(mask_array(active)));
    out.force = nb::cast<FootMatrix>(answer[0]);
    out.motion = nb::cast<FootMatrix>(answer[1]);
    out.payload = nb::borrow(answer[2]);
  }
  void operator()(const Mask& active, const Mask& slide, const FootMatrix& directions,
                  SetSolution<nb::object>& out) const {
    nb::tuple answer = nb::cast<nb::tuple>(function(mask_array(active), mask_array(slide), directions));
    out.force = nb::cast<FootMatrix>(answer[0]);
    out.motion = nb::cast<FootMatrix>(answer[1]);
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
      "check_torque", [](int nv, const Vector& tau) { return check_torque(nv, tau); }, "nv"_a, "tau"_a);
  m.def(
      "check_contact_mask", [](int n, nb::handle mask) { return mask_array(check_contact_mask(n, truthy_mask(mask))); },
      "n_feet"_a, "in_contact"_a);
  m.def("tangential_parts", &tangential_parts, "vectors"_a, "normals"_a);
  m.def(
      "outside_cone",
      [](const FootMatrix& f, const FootMatrix& n, double mu, nb::handle held) {
        return mask_array(outside_cone(f, n, mu, truthy_mask(held)));
      },
      "forces"_a, "normals"_a, "mu"_a, "held"_a);
  m.def("unit_tangential", &unit_tangential, "forces"_a, "normals"_a);
  m.def("solve_mixed", &solve_mixed, "A"_a, "rhs"_a);
  m.def(
      "active_set",
      [](nb::handle candidates, nb::object solve, const FootMatrix& normals, double force_tolerance,
         double motion_tolerance) {
        auto [final_set, solution] = active_set<nb::object>(truthy_mask(candidates), PythonSolve{solve}, normals,
                                                            force_tolerance, motion_tolerance);
        return nb::make_tuple(mask_array(final_set), solution.payload);
      },
      "candidates"_a, "solve"_a, "normals"_a, "force_tolerance"_a, "motion_tolerance"_a,
      "unilateral.active_set with a Python solve(mask) -> (force, motion, payload).");
  m.def(
      "frictional_active_set",
      [](nb::handle mask, nb::handle sliding, const FootMatrix& directions, const FootMatrix& normals, double mu,
         nb::object solve, double force_tolerance, double motion_tolerance, bool unilateral, nb::object may_slip) {
        const std::optional<Mask> may = to_optional_mask(may_slip);
        auto set = frictional_active_set<nb::object>(truthy_mask(mask), truthy_mask(sliding), directions, normals, mu,
                                                     PythonSolve{solve}, force_tolerance, motion_tolerance,
                                                     unilateral, pointer(may));
        return nb::make_tuple(mask_array(set.final), set.solution.payload, mask_array(set.slide), set.directions);
      },
      "mask"_a, "sliding"_a, "directions"_a, "normals"_a, "mu"_a, "solve"_a, "force_tolerance"_a,
      "motion_tolerance"_a, "unilateral"_a, "may_slip"_a = nb::none(),
      "friction.frictional_active_set with a Python solve(active, slide, directions) -> (force, motion, payload).");

  nb::class_<ContactCore>(m, "ContactCore",
                          "A robot's contact Layout, one CartesianSystem and the model terms at a state (tests).")
      .def(nb::init<const Robot&, std::vector<std::string>, bool>(), "robot"_a,
           "leg_names"_a = std::vector<std::string>{}, "structured_mass"_a = true, nb::keep_alive<1, 2>())
      .def_prop_ro("weight", [](const ContactCore& c) { return c.layout.weight; })
      .def_prop_ro("gravity", [](const ContactCore& c) { return c.layout.gravity; })
      .def_prop_ro("leg_names", [](const ContactCore& c) { return c.layout.leg_names; })
      .def("set_state", &ContactCore::set_state, "q"_a, "v"_a, "Model terms at (q, v) (compute_terms).")
      .def(
          "reset", [](ContactCore& c, bool with_inertia) { c.at_state(with_inertia); }, "with_inertia"_a = true,
          "CartesianSystem.reset at the current terms.")
      .def(
          "contact_dynamics",
          [](ContactCore& c, const Vector& tau, nb::handle in_contact, const std::string& dynamics, bool unilateral,
             std::optional<FootMatrix> normals, std::optional<double> friction, nb::object sliding,
             std::optional<FootMatrix> slip_directions) {
            c.at_state(std::nullopt);
            const std::optional<Mask> slide = to_optional_mask(sliding);
            return dynamics_dict(contact_dynamics(c.system, c.terms, tau, truthy_mask(in_contact), dynamics, unilateral,
                                                  pointer(normals), friction, pointer(slide),
                                                  pointer(slip_directions)));
          },
          "tau"_a, "in_contact"_a, "dynamics"_a = "exact", "unilateral"_a = true, "normals"_a = nb::none(),
          "friction"_a = nb::none(), "sliding"_a = nb::none(), "slip_directions"_a = nb::none(),
          "rigid.contact_dynamics at the current state: a dict of the ContactDynamicsResult's members.")
      .def(
          "impact",
          [](ContactCore& c, nb::handle in_contact, const std::string& dynamics, bool unilateral,
             std::optional<FootMatrix> normals, std::optional<double> friction, nb::object sliding,
             std::optional<FootMatrix> slip_directions, nb::object may_slip) {
            c.at_state(std::nullopt);
            const std::optional<Mask> slide = to_optional_mask(sliding), may = to_optional_mask(may_slip);
            return impact_dict(impact(c.system, c.terms, truthy_mask(in_contact), dynamics, unilateral, pointer(normals),
                                      friction, pointer(slide), pointer(slip_directions), pointer(may)));
          },
          "in_contact"_a, "dynamics"_a = "exact", "unilateral"_a = true, "normals"_a = nb::none(),
          "friction"_a = nb::none(), "sliding"_a = nb::none(), "slip_directions"_a = nb::none(),
          "may_slip"_a = nb::none(), "impacts.impact at the current state (pre-impact v = the state's v).")
      .def(
          "project_velocity",
          [](ContactCore& c, const Vector& v, nb::handle in_contact, const FootMatrix& target,
             const std::string& dynamics, nb::object sliding, std::optional<FootMatrix> normals) {
            const std::optional<Mask> slide = to_optional_mask(sliding);
            return project_velocity(c.at_state(std::nullopt), v, truthy_mask(in_contact), target, check_dynamics(dynamics),
                                    pointer(slide), pointer(normals));
          },
          "v"_a, "in_contact"_a, "target_foot_velocities"_a, "dynamics"_a = "exact", "sliding"_a = nb::none(),
          "normals"_a = nb::none(), "impacts.project_velocity with the system as last reset.")
      .def(
          "J_inverse", [](ContactCore& c) { return Matrix(c.at_state(std::nullopt).J_inverse()); })
      .def("Lambda", [](ContactCore& c) { return Matrix(c.at_state(std::nullopt).Lambda()); })
      .def(
          "solve_mass", [](ContactCore& c, const Vector& rhs) { return c.at_state(std::nullopt).solve_mass(rhs); },
          "rhs"_a)
      .def(
          "cartesian_velocity",
          [](ContactCore& c, const Vector& v) { return c.at_state(std::nullopt).cartesian_velocity(v); }, "v"_a)
      .def(
          "cartesian_acceleration",
          [](ContactCore& c, const Vector& a, nb::handle mask) {
            CartesianSystem& s = c.at_state(std::nullopt);
            const Vector drift = Eigen::Map<const Vector>(c.terms.foot_drift.data(), c.terms.foot_drift.size());
            return cartesian_acceleration(s, a, drift, s.layout().contact_rows(truthy_mask(mask)));
          },
          "a"_a, "mask"_a)
      .def(
          "contact_factor",
          [](ContactCore& c, nb::handle mask) {
            const ContactFactor& f = c.at_state(std::nullopt).contact_factor(truthy_mask(mask));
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
          [](ContactCore& c, const Vector& v, nb::handle mask, std::optional<Vector> target) {
            Vector v_after, impulses;
            velocity_jump(c.at_state(std::nullopt), v, truthy_mask(mask), target ? &*target : nullptr, v_after, impulses);
            return nb::make_tuple(v_after, impulses);
          },
          "v"_a, "mask"_a, "target"_a = nb::none())
      .def(
          "exact_solve",
          [](ContactCore& c, const Vector& a0, nb::handle mask) {
            Vector a, xddot;
            FootMatrix forces;
            const Vector drift = Eigen::Map<const Vector>(c.terms.foot_drift.data(), c.terms.foot_drift.size());
            exact_solve(c.at_state(std::nullopt), a0, drift, truthy_mask(mask), a, xddot, forces);
            return nb::make_tuple(a, xddot, forces);
          },
          "a0"_a, "mask"_a)
      .def(
          "sliding_solve",
          [](ContactCore& c, const Vector& a0, nb::handle stick, nb::handle slide, const FootMatrix& normals,
             const FootMatrix& directions, double mu) {
            Vector a, xddot;
            FootMatrix forces;
            const Vector drift = Eigen::Map<const Vector>(c.terms.foot_drift.data(), c.terms.foot_drift.size());
            sliding_solve(c.at_state(std::nullopt), a0, drift, truthy_mask(stick), truthy_mask(slide), normals, directions,
                          mu, a, xddot, forces);
            return nb::make_tuple(a, xddot, forces);
          },
          "a0"_a, "stick"_a, "slide"_a, "normals"_a, "directions"_a, "mu"_a)
      .def(
          "mixed_system",
          [](ContactCore& c, nb::handle stick, nb::handle slide, const FootMatrix& normals,
             const FootMatrix& directions, double mu) {
            MixedSystem mixed;
            mixed_system(c.at_state(std::nullopt), truthy_mask(stick), truthy_mask(slide), normals, directions, mu, mixed);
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
