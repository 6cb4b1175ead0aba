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

#include "bind_arrays.hpp"
#include "bindings.hpp"
#include "body_controller.hpp"
#include "errors.hpp"
#include "stability.hpp"
#include "svd_distributor.hpp"
#include "wrench.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace stickinsect {

namespace {

FootMatrix to_feet(const Eigen::MatrixXd& feet) {
  if (feet.cols() != 3) {
    throw InvalidInputError("feet must have shape (N, 3), got " + python_shape(feet.rows(), feet.cols()));
  }
  return feet;
}

Vector6 to_wrench(const Eigen::VectorXd& wrench) {
  if (wrench.size() != 6) throw InvalidInputError("wrench must have shape (6,), got " + python_shape(wrench.size()));
  return wrench;
}

/// The ModelTerms fields the body controller and the support rule read.
ModelTerms terms_of(const Vector& v, const Matrix3& body_rotation, const Vector3& body_position, const Matrix& M,
                    const Vector& gravity) {
  if (v.size() < 6 || gravity.size() < 6 || M.rows() < 6 || M.cols() < 6) {
    throw InvalidInputError("v, gravity need >= 6 entries and M >= 6 x 6");
  }
  ModelTerms terms;
  terms.v = v;
  terms.body_rotation = body_rotation;
  terms.body_position = body_position;
  terms.M = M;
  terms.gravity = gravity;
  return terms;
}

}  // namespace

void bind_body(nb::module_& m) {
  // ---------------------------------------------------------------- the body controller
  nb::class_<BodyController>(m, "BodyController",
                             "The desired body wrench (4.9, 4.10) with the height integral (control.body.BodyController).")
      .def(
          "__init__",
          [](BodyController* self, double body_height, double body_mass, double total_mass, const Matrix3& body_inertia,
             double gravity, double kp_height, double kd_height, double ki_height, double kp_attitude,
             double kd_attitude, double integral_limit, const std::string& feedforward, const std::string& mass,
             const std::string& inertia) {
            BodyGains gains{kp_height, kd_height, ki_height, kp_attitude, kd_attitude, integral_limit};
            new (self) BodyController(body_height, body_mass, total_mass, body_inertia, gravity, gains, feedforward,
                                      mass, inertia);
          },
          "body_height"_a, "body_mass"_a, "total_mass"_a, "body_inertia"_a, "gravity"_a, "kp_height"_a = 400.0,
          "kd_height"_a = 40.0, "ki_height"_a = 2000.0, "kp_attitude"_a = 400.0, "kd_attitude"_a = 40.0,
          "integral_limit"_a = 2.5e-3, "feedforward"_a = "model", "mass"_a = "total", "inertia"_a = "composite")
      .def(
          "wrench",
          [](BodyController& self, const Vector& v, const Matrix3& body_rotation, const Vector3& body_position,
             const Matrix& M, const Vector& gravity, double dt, double ground_height) {
            return self.wrench(terms_of(v, body_rotation, body_position, M, gravity), dt, ground_height);
          },
          "v"_a, "body_rotation"_a, "body_position"_a, "M"_a, "gravity"_a, "dt"_a = 0.0, "ground_height"_a = 0.0,
          "The wrench from the terms' arrays (v, ^I R_B, ^I p_B, M, G).")
      .def("reset", &BodyController::reset)
      .def_rw("height_integral", &BodyController::height_integral)
      .def_prop_ro("mass", &BodyController::mass);

  m.def(
      "zyx_euler_rates",
      [](const Vector3& angles, const Vector3& omega) { return zyx_euler_rates(angles, omega); }, "angles"_a,
      "angular_velocity_body"_a);

  // ---------------------------------------------------------------- the wrench helpers
  m.def(
      "check_inputs",
      [](const Eigen::MatrixXd& feet, nb::handle in_contact, const Eigen::VectorXd& wrench) {
        const FootMatrix checked_feet = to_feet(feet);  // the reference's order of checks
        const Mask mask = truthy_mask(in_contact);
        check_inputs(checked_feet, mask, to_wrench(wrench));
      },
      "feet"_a, "in_contact"_a, "wrench"_a);
  m.def("check_ground_frame", [](const Matrix3& frame) { check_ground_frame(frame); }, "ground_frame"_a);
  m.def("check_length_scale", &check_length_scale, "length_scale"_a);
  m.def(
      "grasp_matrix", [](const Eigen::MatrixXd& feet, double length_scale) { return grasp_matrix(to_feet(feet), length_scale); },
      "feet"_a, "length_scale"_a = 1.0);
  m.def(
      "wrench_of_forces",
      [](const Eigen::MatrixXd& feet, const Eigen::MatrixXd& forces) {
        return wrench_of_forces(to_feet(feet), to_feet(forces));
      },
      "feet"_a, "forces"_a);
  m.def(
      "wrench_residual",
      [](const Eigen::MatrixXd& feet, const Eigen::MatrixXd& forces, const Eigen::VectorXd& wrench, double length_scale) {
        return wrench_residual(to_feet(feet), to_feet(forces), to_wrench(wrench), length_scale);
      },
      "feet"_a, "forces"_a, "wrench"_a, "length_scale"_a = DEFAULT_LENGTH_SCALE);
  m.def(
      "torques_from_forces",
      [](const std::vector<Matrix3>& jacobians, const Eigen::MatrixXd& forces) {
        return torques_from_forces(jacobians, to_feet(forces));
      },
      "leg_jacobians_body"_a, "forces"_a);
  m.attr("DEFAULT_LENGTH_SCALE") = DEFAULT_LENGTH_SCALE;

  // ---------------------------------------------------------------- the SVD distribution
  m.attr("NEGATIVE_TOLERANCE") = NEGATIVE_TOLERANCE;
  m.attr("SVD_RCOND") = SVD_RCOND;
  nb::class_<SvdDistributor>(m, "SvdDistributor",
                             "Minimum-norm least squares of (4.7) with leg dropping (control.forces.svd).")
      .def(nb::init<int, double, const std::string&, const std::string&>(), "n_feet"_a,
           "length_scale"_a = DEFAULT_LENGTH_SCALE, "drop"_a = "most_negative", "solver"_a = "householder")
      .def(
          "distribute",
          [](SvdDistributor& self, const Eigen::MatrixXd& feet, nb::handle in_contact, const Eigen::VectorXd& wrench,
             std::optional<Matrix3> ground_frame) {
            const Matrix3 frame = ground_frame ? *ground_frame : Matrix3::Identity();
            const FootMatrix checked_feet = to_feet(feet);  // the reference's order of checks
            const Mask mask = truthy_mask(in_contact);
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
      "support_polygon", [](const PlanePoints& points) { return support_polygon(points); }, "points_xy"_a);
  m.def(
      "stability_margin",
      [](const Eigen::Vector2d& com, const Eigen::MatrixXd& feet) {
        if (feet.cols() != 2 && feet.size() != 0) {
          throw InvalidInputError("support_points_xy must have shape (N, 2), got " + python_shape(feet.rows(), feet.cols()));
        }
        const Eigen::Matrix<double, -1, 2> points = feet.size() == 0 ? Eigen::Matrix<double, -1, 2>(0, 2)
                                                                     : Eigen::Matrix<double, -1, 2>(feet);
        return stability_margin(com, points);
      },
      "com_xy"_a, "support_points_xy"_a);
  m.def(
      "support_legs",
      [](const std::string& rule, const Vector3& centre_of_mass, const Eigen::MatrixXd& foot_positions,
         nb::handle in_contact, nb::handle in_stance, double support_margin) {
        ModelTerms terms;
        terms.centre_of_mass = centre_of_mass;
        terms.foot_positions = to_feet(foot_positions);
        return mask_array(support_legs(support_rule_from_string(rule), terms, truthy_mask(in_contact),
                                       truthy_mask(in_stance), support_margin));
      },
      "rule"_a, "centre_of_mass"_a, "foot_positions"_a, "in_contact"_a, "in_stance"_a, "support_margin"_a,
      "WalkingController._support on the terms' centre of mass and (inertial) foot positions.");
}

}  // namespace stickinsect
