// Binding of the body controller, the wrench, the SVD distribution and the support rules
// (control/body.py, control/forces/wrench.py, control/forces/svd.py, control/stability.py):
// thin wrappers taking and returning numpy arrays, for the tests to hold each function to the
// reference's. Distributions come back as dicts (no bound Distribution type, so that the QP's
// binding may bind its own without a clash).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>

#include "bind/arrays.hpp"
#include "bind/bindings.hpp"
#include "common/errors.hpp"
#include "control/body.hpp"
#include "control/forces/svd.hpp"
#include "control/forces/wrench.hpp"
#include "control/stability.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace stickinsect {

namespace {

Vector6 to_wrench(nb::handle wrench) { return vector_argument(wrench, "wrench", 6); }

/// The ModelTerms fields the body controller and the support rule read (the body's rows: the first six).
ModelTerms terms_of(nb::handle v, nb::handle body_rotation, nb::handle body_position, nb::handle M,
                    nb::handle gravity) {
  ModelTerms terms;
  terms.v = vector_argument(v, "v", ANY);
  terms.body_rotation = matrix_argument(body_rotation, "body_rotation", 3, 3);
  terms.body_position = vector_argument(body_position, "body_position", 3);
  terms.M = matrix_argument(M, "M", terms.v.size(), terms.v.size());
  terms.gravity = vector_argument(gravity, "gravity", terms.v.size());
  if (terms.v.size() < 6)
    throw InvalidInputError("v must have >= 6 entries (the body's), got " + python_shape(terms.v.size()));
  return terms;
}

}  // namespace

void bind_body(nb::module_& m) {
  // ---------------------------------------------------------------- the body controller
  nb::class_<BodyController>(
      m, "BodyController",
      "The desired body wrench (4.9, 4.10) with the height integral (control.body.BodyController).")
      .def(
          "__init__",
          [](BodyController* self, double body_height, double body_mass, double total_mass, nb::handle body_inertia,
             double gravity, double kp_height, double kd_height, double ki_height, double kp_attitude,
             double kd_attitude, double integral_limit, const std::string& feedforward, const std::string& mass,
             const std::string& inertia) {
            BodyGains gains{kp_height, kd_height, ki_height, kp_attitude, kd_attitude, integral_limit};
            new (self)
                BodyController(body_height, body_mass, total_mass, matrix_argument(body_inertia, "body_inertia", 3, 3),
                               gravity, gains, feedforward, mass, inertia);
          },
          "body_height"_a, "body_mass"_a, "total_mass"_a, "body_inertia"_a, "gravity"_a, "kp_height"_a = 400.0,
          "kd_height"_a = 40.0, "ki_height"_a = 2000.0, "kp_attitude"_a = 400.0, "kd_attitude"_a = 40.0,
          "integral_limit"_a = 2.5e-3, "feedforward"_a = "model", "mass"_a = "total", "inertia"_a = "composite")
      .def(
          "wrench",
          [](BodyController& self, nb::handle v, nb::handle body_rotation, nb::handle body_position, nb::handle M,
             nb::handle gravity, double dt, double ground_height) {
            return self.wrench(terms_of(v, body_rotation, body_position, M, gravity), dt, ground_height);
          },
          "v"_a, "body_rotation"_a, "body_position"_a, "M"_a, "gravity"_a, "dt"_a = 0.0, "ground_height"_a = 0.0,
          "The wrench from the terms' arrays (v, ^I R_B, ^I p_B, M, G).")
      .def("reset", &BodyController::reset)
      .def_rw("height_integral", &BodyController::height_integral)
      .def_prop_ro("mass", &BodyController::mass);

  m.def(
      "zyx_euler_rates",
      [](nb::handle angles, nb::handle omega) {
        return zyx_euler_rates(vector_argument(angles, "angles", 3),
                               vector_argument(omega, "angular_velocity_body", 3));
      },
      "angles"_a, "angular_velocity_body"_a);

  // ---------------------------------------------------------------- the wrench helpers
  m.def(
      "check_inputs",
      [](nb::handle feet, nb::handle in_contact, nb::handle wrench) {
        const FootMatrix checked_feet = feet_argument(feet, "feet");  // the reference's order of checks
        const Mask mask = mask_argument(in_contact, "in_contact");
        check_inputs(checked_feet, mask, to_wrench(wrench));
      },
      "feet"_a, "in_contact"_a, "wrench"_a);
  m.def(
      "check_ground_frame", [](nb::handle frame) { check_ground_frame(matrix_argument(frame, "ground_frame", 3, 3)); },
      "ground_frame"_a);
  m.def("check_length_scale", &check_length_scale, "length_scale"_a);
  m.def(
      "grasp_matrix",
      [](nb::handle feet, double length_scale) { return grasp_matrix(feet_argument(feet, "feet"), length_scale); },
      "feet"_a, "length_scale"_a = 1.0);
  m.def("wrench_of_forces", on_paired_feet(&wrench_of_forces, "feet", "forces"), "feet"_a, "forces"_a);
  m.def(
      "wrench_residual",
      [](nb::handle feet, nb::handle forces, nb::handle wrench, double length_scale) {
        const FootMatrix points = feet_argument(feet, "feet");
        return wrench_residual(points, feet_argument(forces, "forces", points.rows()), to_wrench(wrench), length_scale);
      },
      "feet"_a, "forces"_a, "wrench"_a, "length_scale"_a = DEFAULT_LENGTH_SCALE);
  m.def(
      "torques_from_forces",
      [](const std::vector<Matrix3>& jacobians, nb::handle forces) {
        return torques_from_forces(jacobians, feet_argument(forces, "forces", static_cast<long>(jacobians.size())));
      },
      "leg_jacobians_body"_a, "forces"_a);
  m.attr("DEFAULT_LENGTH_SCALE") = DEFAULT_LENGTH_SCALE;

  // ---------------------------------------------------------------- the SVD distribution
  m.attr("NEGATIVE_TOLERANCE") = NEGATIVE_TOLERANCE;
  m.attr("SVD_RCOND") = SVD_RCOND;
  nb::class_<SvdDistributor>(m, "SvdDistributor",
                             "Minimum-norm least squares of (4.7) with leg dropping (control.forces.svd).")
      .def(
          "__init__",
          [](SvdDistributor* self, long n_feet, double length_scale, const std::string& drop,
             const std::string& solver) {
            new (self)
                SvdDistributor(static_cast<int>(at_most(n_feet, "n_feet", MAX_FEET)), length_scale, drop, solver);
          },
          "n_feet"_a, "length_scale"_a = DEFAULT_LENGTH_SCALE, "drop"_a = "most_negative", "solver"_a = "householder")
      .def(
          "distribute",
          [](SvdDistributor& self, nb::handle feet, nb::handle in_contact, nb::handle wrench, nb::handle ground_frame) {
            const Matrix3 frame = ground_frame.is_none() ? Matrix3::Identity()
                                                         : Matrix3(matrix_argument(ground_frame, "ground_frame", 3, 3));
            const FootMatrix checked_feet = feet_argument(feet, "feet");  // the reference's order of checks
            const Mask mask = mask_argument(in_contact, "in_contact");
            const Vector6 checked_wrench = to_wrench(wrench);
            return distribution_dict(self.distribute(checked_feet, mask, checked_wrench, frame));
          },
          "feet"_a, "in_contact"_a, "wrench"_a, "ground_frame"_a = nb::none(),
          "The Distribution as a dict (forces, legs_dropped, dropped_mask, residual, method, ...).")
      .def("reset", &SvdDistributor::reset)
      .def_prop_ro("length_scale", &SvdDistributor::length_scale)
      .def_prop_ro("drop", [](const SvdDistributor& self) { return to_string(self.drop()); });

  // ---------------------------------------------------------------- stability and support
  m.def(
      "support_polygon",
      [](nb::handle points) { return support_polygon(matrix_argument(points, "points_xy", ANY, 2)); }, "points_xy"_a);
  m.def(
      "stability_margin",
      [](nb::handle com, nb::handle feet) {
        const Eigen::Vector2d centre = vector_argument(com, "com_xy", 2);
        const Eigen::Matrix<double, -1, 2> points = matrix_argument(feet, "support_points_xy", ANY, 2);
        return stability_margin(centre, points);
      },
      "com_xy"_a, "support_points_xy"_a);
  m.def(
      "support_legs",
      [](const std::string& rule, nb::handle centre_of_mass, nb::handle foot_positions, nb::handle in_contact,
         nb::handle in_stance, double support_margin) {
        ModelTerms terms;
        terms.centre_of_mass = vector_argument(centre_of_mass, "centre_of_mass", 3);
        terms.foot_positions = feet_argument(foot_positions, "foot_positions");
        const long n = terms.foot_positions.rows();
        const Mask contact = mask_argument(in_contact, "in_contact", n);
        return mask_array(support_legs(support_rule_from_string(rule), terms, contact,
                                       mask_argument(in_stance, "in_stance"), support_margin));
      },
      "rule"_a, "centre_of_mass"_a, "foot_positions"_a, "in_contact"_a, "in_stance"_a, "support_margin"_a,
      "WalkingController._support on the terms' centre of mass and (inertial) foot positions.");
}

}  // namespace stickinsect
