// Binding of the CPG, the foot paths and the leg controller (control/gait/cpg.py, control/footpath.py, control/legs.py).
#include "bindings.hpp"

namespace stickinsect {

void bind_gait(nanobind::module_& m) { (void)m; }

}  // namespace stickinsect
