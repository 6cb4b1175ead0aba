// Binding of rigid contact dynamics, friction and impacts (sim/physics/rigid.py, cartesian.py, unilateral.py, friction.py, impacts.py).
#include "bindings.hpp"

namespace stickinsect {

void bind_contact(nanobind::module_& m) { (void)m; }

}  // namespace stickinsect
