// No Python twin (the parts every file shares).
// The core's exceptions: each maps to the Python reference's (errors.py) in the
// binding, so a walk on the core fails, or falls, with the same class and message.
#pragma once

#include <stdexcept>
#include <string>

namespace stickinsect {

/// Base of the core's errors (Python: StickInsectError).
struct CoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// A bad argument or state (Python: InvalidInputError).
struct InvalidInputError : CoreError {
  using CoreError::CoreError;
};
/// NaN or infinity where a number is needed (Python: NonFiniteError).
struct NonFiniteError : CoreError {
  using CoreError::CoreError;
};
/// A solver failed: OSQP's status, too many sub-steps (Python: SolverError).
struct SolverError : CoreError {
  using CoreError::CoreError;
};
/// A leg's 3x3 Jacobian has sigma_min below the tolerance (Python: SingularJacobianError).
struct SingularJacobianError : CoreError {
  SingularJacobianError(int leg_, double sigma_min_, double tolerance_, const std::string& message)
      : CoreError(message), leg(leg_), sigma_min(sigma_min_), tolerance(tolerance_) {}
  int leg;
  double sigma_min;
  double tolerance;
};

}  // namespace stickinsect
