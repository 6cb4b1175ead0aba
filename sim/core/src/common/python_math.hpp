// No Python twin (the parts every file shares).
// Python's arithmetic where C++'s differs, so that the core rounds and wraps as the reference does.
#pragma once

#include <cmath>

namespace stickinsect {

/// Python's float % (and numpy's np.mod): the remainder takes the sign of the divisor.
inline double python_mod(double x, double y) {
  double m = std::fmod(x, y);
  if (m != 0.0) {
    if ((y < 0.0) != (m < 0.0)) m += y;
  } else {
    m = std::copysign(0.0, y);
  }
  return m;
}

}  // namespace stickinsect
