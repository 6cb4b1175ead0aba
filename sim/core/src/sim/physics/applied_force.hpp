// Python twin: sim/physics/inputs.py.
// The generalized forces a step holds and its time step, checked (sim/physics/inputs.py's
// check_time_step, applied_force and body_wrench_force, the push of a run).
#pragma once

#include "insect/robot.hpp"

namespace stickinsect {

/// dt if finite (NonFiniteError "time step must be finite, got nan") and > 0
/// (InvalidInputError "time step must be positive, got 0.0").
double check_time_step(double dt);

/// tau (checked: length nv, finite, zero on the body) plus an optional external_force (nv,
/// finite; may act on the body, e.g. a push) into ``out``. nullptr: none.
void applied_force(int nv, const Vector& tau, const Vector* external_force, Vector& out);

/// The generalized force (nv) of a wrench on the body at its origin, inertial frame: the
/// free-flyer velocity is the body twist in body axes, so the power F . v_origin + T . omega of a
/// force F and torque T (both in I) is that of (R^T F, R^T T) on v[:6], R = ^I R_B from q[3:7]
/// (x, y, z, w). torque nullptr: none.
Vector body_wrench_force(int nv, const Vector& q, const Vector3& force, const Vector3* torque = nullptr);

}  // namespace stickinsect
