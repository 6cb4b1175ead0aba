// Python twin: sim/physics/inputs.py.
// Checked inputs of the contact physics (sim/physics/inputs.py): contact masks, torques, ground
// normals. Every check throws InvalidInputError (or NonFiniteError) with the reference's message.
#pragma once

#include <string>

#include "common/python_text.hpp"
#include "insect/robot.hpp"

namespace stickinsect {

/// A boolean mask of length N ("in_contact must be a boolean array of shape (N,) in leg order, got shape (n,)").
const Mask& check_contact_mask(int n_feet, const Mask& in_contact, const char* name = "in_contact");
/// tau of length nv, finite, zero on the body (inputs.check_torque).
const Vector& check_torque(int nv, const Vector& tau);
/// Ground normals (N, 3) (inputs.check_normals); nullptr passes through (+z).
const FootMatrix* check_normals(int n_feet, const FootMatrix* normals);

}  // namespace stickinsect
