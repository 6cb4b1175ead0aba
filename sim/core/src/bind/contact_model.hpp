// No Python twin (the bindings).
// What the bindings of both contact models (bind/integrator.cpp, bind/compliant.cpp) share.
#pragma once

#include <nanobind/nanobind.h>

#include "bind/arrays.hpp"
#include "insect/robot.hpp"

namespace stickinsect {

/// Binds ``initial_state(q, tolerance=1e-6)`` on a contact model's class: its model terms at q
/// (at rest), then the model's own initial contact state; q is checked against the robot's nq.
template <class Integrator, class... Extra>
void def_initial_state(nanobind::class_<Integrator, Extra...>& cls) {
  cls.def(
      "initial_state",
      [](Integrator& integrator, nanobind::handle q, double tolerance) {
        ModelTerms terms;
        const Robot& robot = integrator.robot();
        integrator.compute_terms(vector_argument(q, "q", robot.nq), Vector::Zero(robot.nv), terms);
        return integrator.initial_state(terms, tolerance);
      },
      nanobind::arg("q"), nanobind::arg("tolerance") = 1e-6);
}

}  // namespace stickinsect
