// Checked inputs of the contact physics (inputs.py): the reference's checks and messages.
#include "contact_inputs.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "errors.hpp"

namespace stickinsect {

std::string python_repr(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0.0) return std::signbit(value) ? "-0.0" : "0.0";
  // The shortest digits that round-trip (Python's repr), then its choice of notation.
  char buffer[64];
  int precision = 1;
  for (; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*e", precision - 1, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  std::string text(buffer);
  const auto e = text.find('e');
  const int exponent = std::atoi(text.c_str() + e + 1);
  std::string digits;
  for (std::size_t i = 0; i < e; ++i)
    if (text[i] >= '0' && text[i] <= '9') digits.push_back(text[i]);
  const std::string sign = value < 0 ? "-" : "";
  const int n = static_cast<int>(digits.size());
  if (exponent < -4 || exponent >= 16) {
    std::string mantissa = digits.substr(0, 1);
    if (n > 1) mantissa += "." + digits.substr(1);
    char exp_text[16];
    std::snprintf(exp_text, sizeof exp_text, "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
    return sign + mantissa + exp_text;
  }
  if (exponent < 0) return sign + "0." + std::string(-exponent - 1, '0') + digits;
  if (exponent + 1 >= n) return sign + digits + std::string(exponent + 1 - n, '0') + ".0";
  return sign + digits.substr(0, exponent + 1) + "." + digits.substr(exponent + 1);
}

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
