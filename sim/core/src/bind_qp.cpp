// Binding of the QP force distribution (control/forces/qp.py).
#include "bindings.hpp"

namespace stickinsect {

void bind_qp(nanobind::module_& m) { (void)m; }

}  // namespace stickinsect
