// Binding of terrains, touchdown location and the rigid integrator (sim/physics/ground.py, heightfield.py, blocks.py, touchdown.py, integrators.py).
#include "bindings.hpp"

namespace stickinsect {

void bind_integrator(nanobind::module_& m) { (void)m; }

}  // namespace stickinsect
