// Binding of the compliant contact model (sim/physics/compliant.py's CompliantIntegrator): numpy
// arrays in and out, for the tests against the reference.
#include <nanobind/eigen/dense.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>

#include <chrono>
#include <memory>

#include "bindings.hpp"
#include "compliant_integrator.hpp"

namespace nb = nanobind;

namespace stickinsect {

namespace {

using BoolOut = nb::ndarray<nb::numpy, bool, nb::ndim<1>>;

nb::object from_mask(const Mask& mask) {
  bool* data = new bool[mask.size() ? mask.size() : 1];
  for (size_t k = 0; k < mask.size(); ++k) data[k] = mask[k];
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<bool*>(p); });
  return nb::cast(BoolOut(data, {mask.size()}, owner), nb::rv_policy::reference);
}

}  // namespace

void bind_compliant(nb::module_& m) {
  nb::class_<CompliantIntegrator>(m, "CompliantIntegrator",
                                  "The compliant contact model (compliant.CompliantIntegrator).")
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
          nb::arg("tangential_damping") = nb::none(), nb::arg("friction") = nb::none(),
          nb::arg("ground") = nb::none(), nb::keep_alive<1, 2>())
      .def_static("check_config", &CompliantIntegrator::check_config, nb::arg("dynamics"))
      .def_prop_ro("stiffness", &CompliantIntegrator::stiffness)
      .def_prop_ro("damping", &CompliantIntegrator::damping)
      .def_prop_ro("k_t", &CompliantIntegrator::k_t)
      .def_prop_ro("c_t", &CompliantIntegrator::c_t)
      .def_prop_ro("friction", &CompliantIntegrator::friction)
      .def_prop_ro("max_iterations", &CompliantIntegrator::max_iterations)
      .def(
          "step",
          [](CompliantIntegrator& integrator, const Vector& q, const Vector& v, const Vector& tau,
             const ContactState& state, double dt, std::optional<Vector> external_force) {
            ModelTerms terms;
            integrator.compute_terms(q, v, terms);
            ContactState current = state;
            const StepResult& result =
                integrator.step(terms, tau, current, dt, external_force ? &*external_force : nullptr);
            nb::dict out;
            out["q"] = result.q;
            out["v"] = result.v;
            out["state"] = nb::cast(result.state, nb::rv_policy::copy);
            out["forces"] = result.forces;
            out["impulses"] = result.impulses;
            out["touchdowns"] = from_mask(result.touchdowns);
            out["liftoffs"] = from_mask(result.liftoffs);
            out["slips"] = from_mask(result.slips);
            out["substeps"] = result.substeps;
            out["foot_positions"] = result.terms.foot_positions;
            return out;
          },
          nb::arg("q"), nb::arg("v"), nb::arg("tau"), nb::arg("state"), nb::arg("dt"),
          nb::arg("external_force") = nb::none(),
          "One step from (q, v) (terms computed first) as a dict of arrays; state is not modified.")
      .def(
          "benchmark",
          [](CompliantIntegrator& integrator, const Vector& q, const Vector& v, const Vector& tau,
             const ContactState& state, double dt, int n) {
            // n chained steps in C++ (each from the last result's terms and state, as a walk
            // does): the mean wall time of one step (s), for benchmarks; no assertion uses it.
            ModelTerms terms;
            integrator.compute_terms(q, v, terms);
            ContactState current = state;
            const ModelTerms* start = &terms;
            const auto begin = std::chrono::steady_clock::now();
            for (int k = 0; k < n; ++k) start = &integrator.step(*start, tau, current, dt).terms;
            const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - begin;
            return elapsed.count() / n;
          },
          nb::arg("q"), nb::arg("v"), nb::arg("tau"), nb::arg("state"), nb::arg("dt"), nb::arg("n"))
      .def(
          "run",
          [](CompliantIntegrator& integrator, const Vector& q, const Vector& v, const Matrix& taus,
             const ContactState& state, double dt) {
            // One chained step in C++ per row of taus, each from the last result's terms (the
            // integrator's own buffer, as a walk passes them): the final q, v, state and forces.
            const int n = static_cast<int>(taus.rows());
            Vector tau(taus.cols());
            ModelTerms terms;
            integrator.compute_terms(q, v, terms);
            ContactState current = state;
            const StepResult* result = nullptr;
            const ModelTerms* start = &terms;
            for (int k = 0; k < n; ++k) {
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
          nb::arg("q"), nb::arg("v"), nb::arg("taus"), nb::arg("state"), nb::arg("dt"))
      .def(
          "initial_state",
          [](CompliantIntegrator& integrator, const Vector& q, double tolerance) {
            ModelTerms terms;
            integrator.compute_terms(q, Vector::Zero(integrator.robot().nv), terms);
            return integrator.initial_state(terms, tolerance);
          },
          nb::arg("q"), nb::arg("tolerance") = 1e-6);
}

}  // namespace stickinsect
