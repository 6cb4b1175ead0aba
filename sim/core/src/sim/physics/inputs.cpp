// Checked inputs of the contact physics (inputs.py): the reference's checks and messages.
#include "sim/physics/inputs.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/errors.hpp"

namespace stickinsect {

const Mask& check_contact_mask(int n_feet, const Mask& in_contact, const char* name) {
  if (static_cast<int>(in_contact.size()) != n_feet)
    throw InvalidInputError(std::string(name) + " must be a boolean array of shape (" + std::to_string(n_feet) +
                            ",) in leg order, got shape (" + std::to_string(in_contact.size()) + ",)");
  return in_contact;
}

const Vector& check_torque(int nv, const Vector& tau) {
  if (tau.size() != nv)
    throw InvalidInputError("tau must have shape (" + std::to_string(nv) + ",), got (" + std::to_string(tau.size()) +
                            ",)");
  if (!std::isfinite(tau.dot(tau))) {
    std::string bad;
    for (Eigen::Index i = 0; i < tau.size(); ++i)
      if (!std::isfinite(tau[i])) bad += (bad.empty() ? "" : ", ") + std::to_string(i);
    if (!bad.empty()) throw NonFiniteError("tau holds non-finite values at indices [" + bad + "]");
  }
  bool body = false;
  for (int i = 0; i < 6; ++i) body |= tau[i] != 0.0;
  if (body) {
    std::string list;
    for (int i = 0; i < 6; ++i) list += (i ? ", " : "") + python_repr(tau[i]);
    throw InvalidInputError("tau[:6] must be zero (the body has no actuator), got [" + list + "]");
  }
  return tau;
}

const FootMatrix* check_normals(int n_feet, const FootMatrix* normals) {
  if (normals != nullptr && normals->rows() != n_feet)
    throw InvalidInputError("normals must have shape (" + std::to_string(n_feet) + ", 3), got (" +
                            std::to_string(normals->rows()) + ", 3)");
  return normals;
}

}  // namespace stickinsect
