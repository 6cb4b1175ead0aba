// Binding of the QP force distribution (control/forces/qp.py): numpy arrays in, a dict out (the
// tests hold it to QPForceDistributor's Distribution).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include "bind/arrays.hpp"
#include "bind/bindings.hpp"
#include "common/errors.hpp"
#include "control/forces/qp.hpp"

namespace nb = nanobind;

namespace stickinsect {

namespace {

/// The arguments of a distribution, checked and converted (n: the feet; ANY where the distributor
/// checks them itself, with the reference's messages).
struct Problem {
  Problem(nb::handle feet_, nb::handle in_contact_, nb::handle wrench_, long n = ANY)
      : feet(feet_argument(feet_, "feet", n)),
        in_contact(mask_argument(in_contact_, "in_contact", n)),
        wrench(vector_argument(wrench_, "wrench", 6)) {}
  FootMatrix feet;
  Mask in_contact;
  Vector6 wrench;
};

Matrix3 ground_frame_argument(nb::handle frame) { return matrix_argument(frame, "ground_frame", 3, 3); }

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
      .def(
          "__init__",
          [](QpDistributor* self, long n_feet, const QpSettings& settings) {
            new (self) QpDistributor(static_cast<int>(at_most(n_feet, "n_feet", MAX_FEET)), settings);
          },
          nb::arg("n_feet"), nb::arg("settings") = QpSettings())
      .def(
          "distribute",
          [](QpDistributor& self, nb::handle feet, nb::handle in_contact, nb::handle wrench, nb::handle ground_frame) {
            const Problem p(feet, in_contact, wrench);
            const Matrix3 frame = ground_frame_argument(ground_frame);
            return distribution_dict(self.distribute(p.feet, p.in_contact, p.wrench, frame));
          },
          nb::arg("feet"), nb::arg("in_contact"), nb::arg("wrench"), nb::arg("ground_frame"))
      .def(
          "distribute_with_solver",
          [](QpDistributor& self, nb::handle feet, nb::handle in_contact, nb::handle wrench, nb::handle ground_frame) {
            const Problem p(feet, in_contact, wrench);
            const Matrix3 frame = ground_frame_argument(ground_frame);
            return distribution_dict(self.distribute_with_solver(p.feet, p.in_contact, p.wrench, frame));
          },
          nb::arg("feet"), nb::arg("in_contact"), nb::arg("wrench"), nb::arg("ground_frame"),
          "The OSQP path even where the closed form would answer (for tests).")
      .def(
          "scaled_problem",
          [](QpDistributor& self, nb::handle feet, nb::handle in_contact, nb::handle wrench) {
            const Problem p(feet, in_contact, wrench, self.n_feet());  // unchecked by the distributor
            self.compute_scaled_problem(p.feet, p.in_contact, p.wrench);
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
