// Checked step inputs (sim/physics/inputs.py): the same checks and messages.
#include "sim/physics/applied_force.hpp"

#include "common/errors.hpp"
#include "sim/physics/inputs.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace stickinsect {

double check_time_step(double dt) {
  if (!std::isfinite(dt)) throw NonFiniteError("time step must be finite, got " + python_repr(dt));
  if (dt <= 0.0) throw InvalidInputError("time step must be positive, got " + python_repr(dt));
  return dt;
}

void applied_force(int nv, const Vector& tau, const Vector* external_force, Vector& out) {
  check_torque(nv, tau);
  if (external_force == nullptr) {
    out = tau;
    return;
  }
  const Vector& external = *external_force;
  if (external.size() != nv)
    throw InvalidInputError("external_force must have shape (" + std::to_string(nv) + ",), got (" +
                            std::to_string(external.size()) + ",)");
  if (!external.allFinite()) {
    std::string values = "[";
    for (Eigen::Index k = 0; k < external.size(); ++k) values += (k ? ", " : "") + python_repr(external[k]);
    throw NonFiniteError("external_force holds non-finite values: " + values + "]");
  }
  out = tau + external;
}

Vector body_wrench_force(int nv, const Vector& q, const Vector3& force, const Vector3* torque) {
  const Matrix3 rotation = Eigen::Map<const Eigen::Quaterniond>(q.data() + 3).toRotationMatrix();
  Vector generalized = Vector::Zero(nv);
  generalized.head<3>() = rotation.transpose() * force;
  if (torque != nullptr) generalized.segment<3>(3) = rotation.transpose() * *torque;
  return generalized;
}

}  // namespace stickinsect
