// The core's exceptions (common/errors.hpp) as the reference's (errors.py): the same class and the
// same message, so a walk on the core fails, or falls, as on the Python backend.
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>

#include <string>

#include "bind/bindings.hpp"
#include "common/errors.hpp"

namespace nb = nanobind;

namespace stickinsect {

void bind_errors(nb::module_& m) {
  (void)m;  // the translator is process-wide; nothing is added to the module
  nb::register_exception_translator([](const std::exception_ptr& error, void*) {
    auto raise = [](const char* name, const char* message) {
      nb::object cls = nb::module_::import_("stickinsect.errors").attr(name);
      PyErr_SetString(cls.ptr(), message);
    };
    try {
      std::rethrow_exception(error);
    } catch (const SingularJacobianError& e) {
      const std::string message = e.what();  // "leg NAME: Jacobian is singular ..."
      const std::string leg = message.substr(4, message.find(':') - 4);
      nb::object cls = nb::module_::import_("stickinsect.errors").attr("SingularJacobianError");
      nb::object instance = cls(leg, e.sigma_min, e.tolerance);
      PyErr_SetObject(cls.ptr(), instance.ptr());
    } catch (const NonFiniteError& e) {
      raise("NonFiniteError", e.what());
    } catch (const InvalidInputError& e) {
      raise("InvalidInputError", e.what());
    } catch (const SolverError& e) {
      raise("SolverError", e.what());
    } catch (const CoreError& e) {
      raise("StickInsectError", e.what());
    }
  });
}

}  // namespace stickinsect
