// Binding of the robot and its model terms (the tests hold them to insect.robot's).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#include "model_terms.hpp"

namespace nb = nanobind;

namespace stickinsect {

void bind_model(nb::module_& m) {
  nb::class_<Robot>(m, "Robot", "The robot as Pinocchio's C++ model (insect.robot.LeggedRobot).")
      .def(nb::init<const std::string&, const std::vector<std::string>&, double>(), nb::arg("urdf_path"),
           nb::arg("foot_frames"), nb::arg("singular_tolerance") = 1e-5)
      .def_prop_ro("nq", [](const Robot& r) { return r.model.nq; })
      .def_prop_ro("nv", [](const Robot& r) { return r.model.nv; })
      .def_prop_ro("n_feet", [](const Robot& r) { return r.n_feet; })
      .def_prop_ro("total_mass", [](const Robot& r) { return r.total_mass; })
      .def_prop_ro("body_mass", [](const Robot& r) { return r.body_mass; })
      .def_prop_ro("attachment_points", [](const Robot& r) { return r.attachment_points; })
      .def(
          "compute_terms",
          [](const Robot& robot, const Vector& q, const Vector& v) {
            pinocchio::Data data(robot.model);
            ModelTerms terms;
            compute_terms(robot, data, q, v, terms);
            nb::dict out;
            out["M"] = terms.M;
            out["nonlinear_effects"] = terms.nonlinear_effects;
            out["gravity"] = terms.gravity;
            out["body_rotation"] = terms.body_rotation;
            out["body_position"] = terms.body_position;
            out["foot_positions"] = terms.foot_positions;
            out["foot_jacobians"] = terms.foot_jacobians;
            out["foot_drift"] = terms.foot_drift;
            out["centre_of_mass"] = terms.centre_of_mass;
            out["foot_velocities"] = terms.foot_velocities();
            out["foot_positions_body"] = terms.foot_positions_body();
            nb::list legs;
            for (const auto& block : terms.leg_jacobians) legs.append(block);
            out["leg_jacobians"] = legs;
            return out;
          },
          nb::arg("q"), nb::arg("v"), "The model terms at (q, v) as a dict of arrays (for tests).")
      .def("integrate", &integrate, nb::arg("q"), nb::arg("dv"));
}

}  // namespace stickinsect
