// Binding of the body controller, the wrench, the SVD distribution and the support rules (control/body.py, control/forces/wrench.py, control/forces/svd.py, control/stability.py).
#include "bindings.hpp"

namespace stickinsect {

void bind_body(nanobind::module_& m) { (void)m; }

}  // namespace stickinsect
