// Binding of terrains, touchdown location and the rigid integrator (sim/physics/ground.py,
// heightfield.py, blocks.py, touchdown.py, state.py, integrators.py): numpy arrays in and out.
#include <nanobind/eigen/dense.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <memory>

#include "bind/arrays.hpp"
#include "bind/bindings.hpp"
#include "bind/contact_model.hpp"
#include "common/errors.hpp"
#include "sim/physics/applied_force.hpp"
#include "sim/physics/blocks.hpp"
#include "sim/physics/heightfield.hpp"
#include "sim/physics/plane_terrain.hpp"
#include "sim/physics/rigid_integrator.hpp"
#include "sim/physics/state.hpp"
#include "sim/physics/touchdown.hpp"

namespace nb = nanobind;

namespace stickinsect {

namespace {

/// The core terrain of a reference terrain object (FlatGround, Slope, HeightField, Blocks).
std::shared_ptr<Terrain> terrain_from_reference(nb::handle terrain) {
  const std::string kind = nb::cast<std::string>(terrain.type().attr("__name__"));
  if (kind == "FlatGround") return std::make_shared<FlatGround>(nb::cast<double>(terrain.attr("height")(0.0, 0.0)));
  if (kind == "Slope")
    return std::make_shared<Slope>(nb::cast<double>(terrain.attr("angle_x")), nb::cast<double>(terrain.attr("angle_y")),
                                   nb::cast<double>(terrain.attr("height0")));
  if (kind == "HeightField")
    return std::make_shared<HeightField>(
        nb::cast<HeightField::Grid>(terrain.attr("grid")), nb::cast<Eigen::Vector2d>(terrain.attr("spacing")),
        nb::cast<Eigen::Vector2d>(terrain.attr("origin")), nb::cast<std::string>(terrain.attr("outside")));
  if (kind == "Blocks")
    return std::make_shared<Blocks>(nb::cast<Blocks::Table>(terrain.attr("blocks")),
                                    nb::cast<double>(terrain.attr("base_height")),
                                    nb::cast<double>(terrain.attr("bevel")));
  throw InvalidInputError("no core terrain for " + kind);
}

}  // namespace

void bind_integrator(nb::module_& m) {
  nb::class_<Terrain>(m, "Terrain", "A ground surface z = height(x, y) (sim.physics.ground.Terrain).")
      .def("height", &Terrain::height, nb::arg("x"), nb::arg("y"))
      .def("normal", &Terrain::normal, nb::arg("x"), nb::arg("y"))
      .def(
          "heights", [](const Terrain& t, nb::handle points) { return t.heights(feet_argument(points, "points")); },
          nb::arg("points"))
      .def(
          "normals", [](const Terrain& t, nb::handle points) { return t.normals(feet_argument(points, "points")); },
          nb::arg("points"))
      .def(
          "clearances",
          [](const Terrain& t, nb::handle points) { return t.clearances(feet_argument(points, "points")); },
          nb::arg("points"))
      .def(
          "surface_points",
          [](const Terrain& t, nb::handle points) { return t.surface_points(feet_argument(points, "points")); },
          nb::arg("points"))
      .def_prop_ro("is_flat", &Terrain::is_flat);
  nb::class_<FlatGround, Terrain>(m, "FlatGround").def(nb::init<double>(), nb::arg("height") = 0.0);
  nb::class_<Slope, Terrain>(m, "Slope")
      .def(nb::init<double, double, double>(), nb::arg("angle_x"), nb::arg("angle_y") = 0.0, nb::arg("height") = 0.0);
  nb::class_<HeightField, Terrain>(m, "HeightField")
      .def(
          "__init__",
          [](HeightField* self, nb::handle heights, nb::handle spacing, nb::handle origin, const std::string& outside) {
            new (self)
                HeightField(matrix_argument(heights, "heights", ANY, ANY), vector_argument(spacing, "spacing", 2),
                            vector_argument(origin, "origin", 2), outside);
          },
          nb::arg("heights"), nb::arg("spacing"), nb::arg("origin"), nb::arg("outside") = "clamp");
  nb::class_<Blocks, Terrain>(m, "Blocks")
      .def(
          "__init__",
          [](Blocks* self, nb::handle blocks, double base_height, double bevel) {
            new (self) Blocks(matrix_argument(blocks, "blocks", ANY, 5), base_height, bevel);
          },
          nb::arg("blocks"), nb::arg("base_height") = 0.0, nb::arg("bevel") = 2e-4);
  m.def("terrain_from_reference", &terrain_from_reference, nb::arg("terrain"),
        "The core terrain equal to a sim.physics terrain (FlatGround, Slope, HeightField, Blocks).");

  nb::class_<ContactState>(m, "ContactState", "Which feet are down and where (sim.physics.state.ContactState).")
      .def(
          "__init__",
          [](ContactState* self, nb::handle in_contact, nb::handle anchors, nb::handle sliding,
             nb::handle slip_directions) {
            const Mask contact = mask_argument(in_contact, "in_contact");
            const long n = count_argument(static_cast<long>(contact.size()), "the number of feet", 0, MAX_FEET);
            new (self) ContactState(contact, feet_argument(anchors, "anchors", n));
            if (!sliding.is_none()) self->sliding = mask_argument(sliding, "sliding", n);
            if (!slip_directions.is_none())
              self->slip_directions = feet_argument(slip_directions, "slip_directions", n);
          },
          nb::arg("in_contact"), nb::arg("anchors"), nb::arg("sliding") = nb::none(),
          nb::arg("slip_directions") = nb::none())
      .def_static(
          "airborne",
          [](long n_feet) {
            return ContactState::airborne(static_cast<int>(count_argument(n_feet, "n_feet", 0, MAX_FEET)));
          },
          nb::arg("n_feet"))
      .def_static(
          "from_feet",
          [](nb::handle feet, const Terrain& ground, double tolerance) {
            return ContactState::from_feet(feet_argument(feet, "foot_positions"), ground, tolerance);
          },
          nb::arg("foot_positions"), nb::arg("ground"), nb::arg("tolerance") = 1e-6)
      .def_prop_ro("in_contact", [](const ContactState& s) { return mask_array(s.in_contact); })
      .def_prop_ro("sliding", [](const ContactState& s) { return mask_array(s.sliding); })
      .def_prop_ro("anchors", [](const ContactState& s) { return s.anchors; })
      .def_prop_ro("slip_directions", [](const ContactState& s) { return s.slip_directions; })
      .def(
          "put_down",
          [](ContactState& s, nb::handle feet, nb::handle points) {
            s.put_down(mask_argument(feet, "feet", s.n_feet()), feet_argument(points, "points", s.n_feet()));
          },
          nb::arg("feet"), nb::arg("points"))
      .def(
          "lift", [](ContactState& s, nb::handle feet) { s.lift(mask_argument(feet, "feet", s.n_feet())); },
          nb::arg("feet"))
      .def(
          "stick", [](ContactState& s, nb::handle feet) { s.stick(mask_argument(feet, "feet", s.n_feet())); },
          nb::arg("feet"))
      .def(
          "set_sliding",
          [](ContactState& s, nb::handle sliding, nb::handle directions) {
            s.set_sliding(mask_argument(sliding, "sliding", s.n_feet()),
                          feet_argument(directions, "directions", s.n_feet()));
          },
          nb::arg("sliding"), nb::arg("directions"));

  m.def("first_root", &first_root, nb::arg("c0"), nb::arg("c1"), nb::arg("c2"), nb::arg("horizon"));
  m.def(
      "locate_touchdown",
      [](const Robot& robot, nb::handle q, nb::handle v, nb::handle cartesian_acceleration, nb::handle free,
         double horizon, const Terrain& ground, const std::string& scheme, double tolerance) {
        ModelData data(robot);
        ModelTerms terms;
        compute_terms(robot, data, vector_argument(q, "q", robot.nq), vector_argument(v, "v", robot.nv), terms);
        TouchdownWorkspace workspace;
        double time = 0.0;
        Mask which;
        const bool found =
            locate_touchdown(terms, vector_argument(cartesian_acceleration, "cartesian_acceleration", robot.nv),
                             mask_argument(free, "free", robot.n_feet), horizon, ground, check_scheme(scheme),
                             tolerance, time, which, workspace);
        return nb::make_tuple(time, found ? mask_array(which) : nb::none());
      },
      nb::arg("robot"), nb::arg("q"), nb::arg("v"), nb::arg("cartesian_acceleration"), nb::arg("free"),
      nb::arg("horizon"), nb::arg("ground"), nb::arg("scheme"), nb::arg("tolerance"),
      "touchdown.locate_touchdown at compute_terms(q, v): (time, which mask or None).");

  m.def(
      "body_wrench_force",
      [](const Robot& robot, nb::handle q, nb::handle force, nb::handle torque) {
        const std::optional<Vector> moment = optional_argument(torque, vector_argument, "torque", 3L);
        const Vector3 moment3 = moment ? Vector3(*moment) : Vector3::Zero();
        return body_wrench_force(robot.nv, vector_argument(q, "q", robot.nq), vector_argument(force, "force", 3),
                                 moment ? &moment3 : nullptr);
      },
      nb::arg("robot"), nb::arg("q"), nb::arg("force"), nb::arg("torque") = nb::none(),
      "inputs.body_wrench_force: the generalized force of a wrench (I) on the body at its origin.");

  nb::class_<RigidIntegrator> binding(m, "RigidIntegrator", "The rigid contact model (integrators.RigidIntegrator).");
  binding
      .def(
          "__init__",
          [](RigidIntegrator* self, const Robot& robot, const std::string& scheme, const std::string& dynamics,
             std::shared_ptr<Terrain> ground, bool locate_touchdown, double contact_tolerance,
             std::optional<double> friction, std::vector<std::string> leg_names) {
            new (self) RigidIntegrator(robot, scheme, dynamics, std::move(ground), locate_touchdown, contact_tolerance,
                                       friction, std::move(leg_names));
          },
          nb::arg("robot"), nb::arg("scheme") = "semi_implicit", nb::arg("dynamics") = "exact",
          nb::arg("ground") = nb::none(), nb::arg("locate_touchdown") = true, nb::arg("contact_tolerance") = 1e-9,
          nb::arg("friction") = nb::none(), nb::arg("leg_names") = std::vector<std::string>{}, nb::keep_alive<1, 2>())
      .def_prop_ro("max_substeps", &RigidIntegrator::max_substeps)
      .def_prop_ro("friction", &RigidIntegrator::friction)
      .def_prop_ro("contact_tolerance", &RigidIntegrator::contact_tolerance)
      .def_prop_ro("locate_touchdown", &RigidIntegrator::locates_touchdown)
      .def(
          "step",
          [](RigidIntegrator& integrator, nb::handle q, nb::handle v, nb::handle tau, const ContactState& state,
             double dt, nb::handle external_force) {
            const StepResult& result = step_from(integrator, integrator.robot(), q, v, tau, state, dt, external_force);
            nb::dict out = step_result_dict(result);
            out["last_forces"] = integrator.last_dynamics().forces;
            return out;
          },
          nb::arg("q"), nb::arg("v"), nb::arg("tau"), nb::arg("state"), nb::arg("dt"),
          nb::arg("external_force") = nb::none(),
          "One step from (q, v) (terms computed first) as a dict of arrays; state is not modified.")
      .def(
          "benchmark",
          [](RigidIntegrator& integrator, nb::handle q, nb::handle v, nb::handle tau, const ContactState& state,
             double dt, long n) { return benchmark_steps(integrator, integrator.robot(), q, v, tau, state, dt, n); },
          nb::arg("q"), nb::arg("v"), nb::arg("tau"), nb::arg("state"), nb::arg("dt"), nb::arg("n"));
  def_initial_state(binding);
}

}  // namespace stickinsect
