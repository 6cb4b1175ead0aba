// Binding of the robot and its model terms (the tests hold them to insect.robot's).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <stdexcept>

#include "bind/arrays.hpp"
#include "bind/bindings.hpp"
#include "common/errors.hpp"
#include "insect/robot.hpp"

namespace nb = nanobind;

namespace stickinsect {

namespace {

/// The model terms computed into buffers of their own (Python sees them as numpy views).
struct TermsWorkspace {
  explicit TermsWorkspace(const Robot& robot_) : robot(robot_), data(robot_) {}
  const Robot& robot;
  ModelData data;
  ModelTerms terms;
};

}  // namespace

void bind_model(nb::module_& m) {
  nb::class_<Robot>(m, "Robot", "The robot as Pinocchio's C++ model (insect.robot.LeggedRobot).")
      .def(
          "__init__",
          [](Robot* self, const std::string& urdf_path, const std::vector<std::string>& foot_frames,
             double singular_tolerance) {
            try {
              new (self) Robot(urdf_path, foot_frames, singular_tolerance);
            } catch (const std::invalid_argument& error) {  // Pinocchio's and ours: a file or frame that is not there
              throw InvalidInputError(error.what());
            }
          },
          nb::arg("urdf_path"), nb::arg("foot_frames"), nb::arg("singular_tolerance") = 1e-5)
      .def_prop_ro("nq", [](const Robot& r) { return r.nq; })
      .def_prop_ro("nv", [](const Robot& r) { return r.nv; })
      .def_prop_ro("n_feet", [](const Robot& r) { return r.n_feet; })
      .def_prop_ro("total_mass", [](const Robot& r) { return r.total_mass; })
      .def_prop_ro("body_mass", [](const Robot& r) { return r.body_mass; })
      .def_prop_ro("attachment_points", [](const Robot& r) { return r.attachment_points; })
      .def(
          "compute_terms",
          [](const Robot& robot, nb::handle q, nb::handle v) {
            ModelData data(robot);
            ModelTerms terms;
            compute_terms(robot, data, vector_argument(q, "q", robot.nq), vector_argument(v, "v", robot.nv), terms);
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
      .def(
          "integrate",
          [](const Robot& robot, nb::handle q, nb::handle dv) {
            return integrate(robot, vector_argument(q, "q", robot.nq), vector_argument(dv, "dv", robot.nv));
          },
          nb::arg("q"), nb::arg("dv"));

  nb::class_<ModelTerms>(m, "ModelTerms", "The model terms at one state (insect.robot.ModelTerms); views, read-only.")
      .def_ro("q", &ModelTerms::q)
      .def_ro("v", &ModelTerms::v)
      .def_ro("M", &ModelTerms::M)
      .def_ro("nonlinear_effects", &ModelTerms::nonlinear_effects)
      .def_ro("gravity", &ModelTerms::gravity)
      .def_ro("body_rotation", &ModelTerms::body_rotation)
      .def_ro("body_position", &ModelTerms::body_position)
      .def_ro("foot_positions", &ModelTerms::foot_positions)
      .def_ro("foot_jacobians", &ModelTerms::foot_jacobians)
      .def_ro("foot_drift", &ModelTerms::foot_drift)
      .def_ro("centre_of_mass", &ModelTerms::centre_of_mass);
  nb::class_<TermsWorkspace>(m, "ModelTermsWorkspace",
                             "compute_terms into buffers of its own: the model terms from Python without copies.")
      .def(nb::init<const Robot&>(), nb::arg("robot"), nb::keep_alive<1, 2>())
      .def(
          "compute",
          [](TermsWorkspace& w, const Vector& q, const Vector& v) -> const ModelTerms& {
            check_size("q", q.size(), w.robot.nq);  // typed (no conversion of ours): the benchmark's hot call
            check_size("v", v.size(), w.robot.nv);
            compute_terms(w.robot, w.data, q, v, w.terms);
            return w.terms;
          },
          nb::arg("q"), nb::arg("v"), nb::rv_policy::reference_internal,
          "The terms at (q, v); valid until the next call.");
}

}  // namespace stickinsect
