// Binding of the QP force distribution (control/forces/qp.py): numpy arrays in, a dict out (the
// tests hold it to QPForceDistributor's Distribution).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include "bind_arrays.hpp"
#include "bindings.hpp"
#include "qp_distributor.hpp"

namespace nb = nanobind;

namespace stickinsect {

namespace {

using BoolVector = Eigen::Matrix<bool, Eigen::Dynamic, 1>;

Mask to_mask(const BoolVector& v) { return Mask(v.data(), v.data() + v.size()); }

}  // namespace

void bind_qp(nb::module_& m) {
  nb::class_<QpSettings>(m, "QpSettings", "The force-distribution QP (control.forces.qp.QPSettings).")
      .def(nb::init<>())
      .def_rw("mu", &QpSettings::mu)
      .def_rw("max_normal_force", &QpSettings::max_normal_force)
      .def_rw("wrench_weights", &QpSettings::wrench_weights)
      .def_rw("force_regularisation", &QpSettings::force_regularisation)
      .def_rw("length_scale", &QpSettings::length_scale)
      .def_rw("force_scale", &QpSettings::force_scale)
      .def_rw("backend", &QpSettings::backend)
      .def_rw("eps_abs", &QpSettings::eps_abs)
      .def_rw("eps_rel", &QpSettings::eps_rel)
      .def_rw("max_iter", &QpSettings::max_iter)
      .def_rw("polishing", &QpSettings::polishing)
      .def("validate", &QpSettings::validate)
      .def("__repr__", &QpSettings::repr);

  nb::class_<QpDistributor>(m, "QpDistributor",
                            "The QP force distribution on OSQP (control.forces.qp.QPForceDistributor).")
      .def(nb::init<int, const QpSettings&>(), nb::arg("n_feet"), nb::arg("settings") = QpSettings())
      .def(
          "distribute",
          [](QpDistributor& self, const FootMatrix& feet, const BoolVector& in_contact, const Vector6& wrench,
             const Matrix3& ground_frame) {
            return distribution_dict(self.distribute(feet, to_mask(in_contact), wrench, ground_frame));
          },
          nb::arg("feet"), nb::arg("in_contact"), nb::arg("wrench"), nb::arg("ground_frame"))
      .def(
          "distribute_with_solver",
          [](QpDistributor& self, const FootMatrix& feet, const BoolVector& in_contact, const Vector6& wrench,
             const Matrix3& ground_frame) {
            return distribution_dict(self.distribute_with_solver(feet, to_mask(in_contact), wrench, ground_frame));
          },
          nb::arg("feet"), nb::arg("in_contact"), nb::arg("wrench"), nb::arg("ground_frame"),
          "The OSQP path even where the closed form would answer (for tests).")
      .def(
          "scaled_problem",
          [](QpDistributor& self, const FootMatrix& feet, const BoolVector& in_contact, const Vector6& wrench) {
            self.compute_scaled_problem(feet, to_mask(in_contact), wrench);
            return nb::make_tuple(Matrix(self.P()), Vector(self.q()), self.force_scale());
          },
          nb::arg("feet"), nb::arg("in_contact"), nb::arg("wrench"),
          "(P, q, force scale) of the QP, the reference's _scaled_problem (for tests).")
      .def("reset", &QpDistributor::reset)
      .def_prop_ro("n_feet", &QpDistributor::n_feet)
      .def_prop_ro("settings", &QpDistributor::settings)
      .def_prop_ro("solves", &QpDistributor::solves)
      .def_prop_ro("inaccurate_solves", &QpDistributor::inaccurate_solves)
      .def_prop_ro("polish_status", &QpDistributor::polish_status)
      .def_prop_ro("previous", &QpDistributor::previous)
      .def_prop_ro("previous_dual", &QpDistributor::previous_dual);
}

}  // namespace stickinsect
