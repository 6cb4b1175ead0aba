// Binding of the controller step and the walk loop (control/controller.py, sim/simulation.py).
#include "bindings.hpp"

namespace stickinsect {

void bind_walk(nanobind::module_& m) { (void)m; }

}  // namespace stickinsect
