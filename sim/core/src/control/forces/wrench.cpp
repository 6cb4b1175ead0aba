// The wrench side of the force distribution (control/forces/wrench.py); see control/forces/wrench.hpp.
#include "control/forces/wrench.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "common/errors.hpp"

namespace stickinsect {

void check_inputs(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench) {
  const long n = feet.rows();
  if (static_cast<long>(in_contact.size()) != n) {
    throw InvalidInputError("in_contact must have shape (" + std::to_string(n) + ",) to match feet, got " +
                            python_shape(static_cast<long>(in_contact.size())));
  }
  // One finite sum is finite exactly when no entry is NaN or inf (barring overflow, which the
  // exact check then clears), as in the reference.
  if (!std::isfinite(feet.sum() + wrench.sum()) && !(feet.allFinite() && wrench.allFinite())) {
    throw NonFiniteError("feet or wrench hold non-finite values: feet " + python_nested_list(feet) + ", wrench " +
                         python_list(wrench));
  }
}

void check_ground_frame(const Matrix3& frame) {
  // np.allclose(R^T R, I, atol=1e-8) written out, in the reference's operation order; a NaN or
  // inf entry makes a product non-finite, and every comparison with it false.
  const double a = frame(0, 0), b = frame(0, 1), c = frame(0, 2);
  const double d = frame(1, 0), e = frame(1, 1), f = frame(1, 2);
  const double g = frame(2, 0), h = frame(2, 1), i = frame(2, 2);
  const double diagonal[3] = {a * a + d * d + g * g - 1.0, b * b + e * e + h * h - 1.0, c * c + f * f + i * i - 1.0};
  const double off_diagonal[3] = {a * b + d * e + g * h, a * c + d * f + g * i, b * c + e * f + h * i};
  bool ok = true;
  for (double x : diagonal) ok = ok && std::abs(x) <= 1e-8 + 1e-5;
  for (double x : off_diagonal) ok = ok && std::abs(x) <= 1e-8;
  if (!ok) {
    throw InvalidInputError("ground_frame must be a finite rotation matrix (orthonormal), got " +
                            python_nested_list(frame));
  }
}

double check_length_scale(double length_scale) {
  if (!(std::isfinite(length_scale) && length_scale > 0.0)) {
    throw InvalidInputError("length_scale must be a positive length in m, got " + python_repr(length_scale));
  }
  return length_scale;
}

void fill_grasp(Eigen::Ref<Matrix> matrix, const FootMatrix& scaled_feet) {
  const long k = scaled_feet.rows();
  matrix.setZero();
  for (long foot = 0; foot < k; ++foot) {
    const long c = 3 * foot;
    const double x = scaled_feet(foot, 0), y = scaled_feet(foot, 1), z = scaled_feet(foot, 2);
    matrix(0, c) = 1.0;
    matrix(1, c + 1) = 1.0;
    matrix(2, c + 2) = 1.0;
    // p^ = [[0, -z, y], [z, 0, -x], [-y, x, 0]]
    matrix(3, c + 1) = -z;
    matrix(3, c + 2) = y;
    matrix(4, c) = z;
    matrix(4, c + 2) = -x;
    matrix(5, c) = -y;
    matrix(5, c + 1) = x;
  }
}

Matrix grasp_matrix(const FootMatrix& feet, double length_scale) {
  Matrix matrix(6, 3 * feet.rows());
  const FootMatrix scaled = feet / length_scale;
  fill_grasp(matrix, scaled);
  return matrix;
}

Vector6 wrench_of_forces(const FootMatrix& feet, const FootMatrix& forces) {
  // sum_i p_i x f_i written out as the reference's dot products, y . fz - z . fy etc.
  double f0 = 0.0, f1 = 0.0, f2 = 0.0, yfz = 0.0, zfy = 0.0, zfx = 0.0, xfz = 0.0, xfy = 0.0, yfx = 0.0;
  for (long k = 0; k < feet.rows(); ++k) {
    const double x = feet(k, 0), y = feet(k, 1), z = feet(k, 2);
    const double fx = forces(k, 0), fy = forces(k, 1), fz = forces(k, 2);
    f0 += fx;
    f1 += fy;
    f2 += fz;
    yfz += y * fz;
    zfy += z * fy;
    zfx += z * fx;
    xfz += x * fz;
    xfy += x * fy;
    yfx += y * fx;
  }
  Vector6 wrench;
  wrench << f0, f1, f2, yfz - zfy, zfx - xfz, xfy - yfx;
  return wrench;
}

double wrench_residual(const FootMatrix& feet, const FootMatrix& forces, const Vector6& wrench, double length_scale) {
  Vector6 error = wrench_of_forces(feet, forces) - wrench;
  error.tail<3>() /= length_scale;
  double sum = 0.0;
  for (int i = 0; i < 6; ++i) sum += error[i] * error[i];
  return std::sqrt(sum);
}

FootMatrix torques_from_forces(const std::vector<Matrix3>& leg_jacobians_body, const FootMatrix& forces) {
  const long n = forces.rows();
  if (static_cast<long>(leg_jacobians_body.size()) != n) {
    throw InvalidInputError("leg_jacobians_body must have shape (" + std::to_string(n) +
                            ", 3, 3) to match forces, got " + std::to_string(leg_jacobians_body.size()) + " legs");
  }
  FootMatrix torques(n, 3);
  for (long k = 0; k < n; ++k) {
    const Matrix3& jacobian = leg_jacobians_body[static_cast<size_t>(k)];
    for (int j = 0; j < 3; ++j) {
      torques(k, j) = -(jacobian(0, j) * forces(k, 0) + jacobian(1, j) * forces(k, 1) + jacobian(2, j) * forces(k, 2));
    }
  }
  return torques;
}

// ---------------------------------------------------------------------- Python formatting

}  // namespace stickinsect
