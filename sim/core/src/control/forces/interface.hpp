// Python twin: control/forces/interface.py.
// The force-distribution interface of the core (control/forces/interface.py): the ground
// forces on the feet that best produce the body controller's wrench (thesis 4.7).
#pragma once

#include <string>

#include "insect/robot.hpp"

namespace stickinsect {

using Vector6 = Eigen::Matrix<double, 6, 1>;

/// A force distribution with its diagnostics (control.forces.Distribution).
struct Distribution {
  FootMatrix forces;      ///< N x 3, body coordinates; zero rows for feet not used
  int legs_dropped = 0;   ///< legs the SVD dropped for a negative normal force (0 for the QP)
  Mask dropped_mask;      ///< which legs were dropped
  double residual = 0.0;  ///< ||[df; dtau / l]|| in N (wrench.wrench_residual)
  std::string method;     ///< "svd", "qp", ...
  std::string status = "solved";
  int iterations = 0;
  bool fallback_used = false;
};

/// What the body controller needs from a force distribution (control.forces.ForceDistributor).
class ForceDistributor {
 public:
  virtual ~ForceDistributor() = default;
  /// Ground forces on the feet of ``in_contact`` that best produce ``wrench``.
  ///
  /// feet: N x 3 foot positions in body coordinates; wrench: (force, torque) on the body in
  /// body coordinates (4.9, 4.10); ground_frame: ^B R_I (its last column is the ground normal
  /// in body axes). May keep state between calls (warm starts). Throws SolverError.
  virtual Distribution distribute(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench,
                                  const Matrix3& ground_frame) = 0;
  /// Forget warm starts (a fresh distributor).
  virtual void reset() {}
};

}  // namespace stickinsect
