// Binding of the Python-style number text (for tests: the messages equal the reference's).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>

#include "bind/arrays.hpp"
#include "bind/bindings.hpp"
#include "common/python_text.hpp"

namespace nb = nanobind;

namespace stickinsect {

void bind_text(nb::module_& m) {
  m.def("python_repr", &python_repr, nb::arg("x"));
  m.def("numpy_str", [](nb::handle x) { return numpy_str(vector_argument(x, "x", ANY)); }, nb::arg("x"));
  m.def("python_list", [](nb::handle x) { return python_list(vector_argument(x, "x", ANY)); }, nb::arg("x"));
  m.def("python_str", &python_str, nb::arg("s"));
}

}  // namespace stickinsect
