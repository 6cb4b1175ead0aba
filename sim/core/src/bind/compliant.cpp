// Binding of the compliant contact model (sim/physics/compliant.py's CompliantIntegrator): numpy
// arrays in and out, for the tests against the reference.
#include <nanobind/eigen/dense.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>

#include <memory>

#include "bind/arrays.hpp"
#include "bind/bindings.hpp"
#include "bind/contact_model.hpp"
#include "sim/physics/compliant.hpp"

namespace nb = nanobind;

namespace stickinsect {

void bind_compliant(nb::module_& m) {
  nb::class_<CompliantIntegrator> binding(m, "CompliantIntegrator",
                                          "The compliant contact model (compliant.CompliantIntegrator).");
  binding
      .def(
          "__init__",
          [](CompliantIntegrator* self, const Robot& robot, double stiffness, double damping,
             std::optional<double> tangential_stiffness, std::optional<double> tangential_damping,
             std::optional<double> friction, std::shared_ptr<Terrain> ground) {
            new (self) CompliantIntegrator(robot, stiffness, damping, tangential_stiffness, tangential_damping,
                                           friction, std::move(ground));
          },
          nb::arg("robot"), nb::arg("stiffness") = DEFAULT_COMPLIANT_STIFFNESS,
          nb::arg("damping") = DEFAULT_COMPLIANT_DAMPING, nb::arg("tangential_stiffness") = nb::none(),
          nb::arg("tangential_damping") = nb::none(), nb::arg("friction") = nb::none(), nb::arg("ground") = nb::none(),
          nb::keep_alive<1, 2>())
      .def_static("check_config", &CompliantIntegrator::check_config, nb::arg("dynamics"))
      .def_prop_ro("stiffness", &CompliantIntegrator::stiffness)
      .def_prop_ro("damping", &CompliantIntegrator::damping)
      .def_prop_ro("k_t", &CompliantIntegrator::k_t)
      .def_prop_ro("c_t", &CompliantIntegrator::c_t)
      .def_prop_ro("friction", &CompliantIntegrator::friction)
      .def_prop_ro("max_iterations", &CompliantIntegrator::max_iterations)
      .def(
          "step",
          [](CompliantIntegrator& integrator, nb::handle q, nb::handle v, nb::handle tau, const ContactState& state,
             double dt, nb::handle external_force) {
            const StepResult& result = step_from(integrator, integrator.robot(), q, v, tau, state, dt, external_force);
            return step_result_dict(result);
          },
          nb::arg("q"), nb::arg("v"), nb::arg("tau"), nb::arg("state"), nb::arg("dt"),
          nb::arg("external_force") = nb::none(),
          "One step from (q, v) (terms computed first) as a dict of arrays; state is not modified.")
      .def(
          "benchmark",
          [](CompliantIntegrator& integrator, nb::handle q, nb::handle v, nb::handle tau, const ContactState& state,
             double dt, long n) { return benchmark_steps(integrator, integrator.robot(), q, v, tau, state, dt, n); },
          nb::arg("q"), nb::arg("v"), nb::arg("tau"), nb::arg("state"), nb::arg("dt"), nb::arg("n"))
      .def(
          "run",
          [](CompliantIntegrator& integrator, nb::handle q, nb::handle v, nb::handle torques, const ContactState& state,
             double dt) {
            // One chained step in C++ per row of taus, each from the last result's terms (the
            // integrator's own buffer, as a walk passes them): the final q, v, state and forces.
            const Robot& robot = integrator.robot();
            const Matrix taus = matrix_argument(torques, "taus", ANY, robot.nv);
            const Eigen::Index n = taus.rows();
            Vector tau(taus.cols());
            ModelTerms terms;
            integrator.compute_terms(vector_argument(q, "q", robot.nq), vector_argument(v, "v", robot.nv), terms);
            ContactState current = state;
            const StepResult* result = nullptr;
            const ModelTerms* start = &terms;
            for (Eigen::Index k = 0; k < n; ++k) {
              tau = taus.row(k).transpose();
              result = &integrator.step(*start, tau, current, dt);
              start = &result->terms;
            }
            nb::dict out;
            out["q"] = start->q;
            out["v"] = start->v;
            out["state"] = nb::cast(current, nb::rv_policy::copy);
            out["forces"] = result ? result->forces : FootMatrix::Zero(integrator.robot().n_feet, 3);
            return out;
          },
          nb::arg("q"), nb::arg("v"), nb::arg("taus"), nb::arg("state"), nb::arg("dt"));
  def_initial_state(binding);
}

}  // namespace stickinsect
