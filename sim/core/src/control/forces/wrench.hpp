// Python twin: control/forces/wrench.py.
// The wrench side of the force distribution (control/forces/wrench.py): the matrix of thesis
// eq. 4.7, the wrench of ground forces (4.5-4.7), how far forces miss a wrench, the joint
// torques that realise them (4.11), and the input checks the distributors share.
//
// Feet are in body coordinates relative to the body's centre of mass; the wrench is (force,
// torque) on the body in body coordinates. The wrench error is ||[df; dtau / l]|| with a
// length scale l (DEFAULT_LENGTH_SCALE = 20 mm): a torque error tau counts as a force error
// tau / l.
#pragma once

#include <string>
#include <vector>

#include "common/python_text.hpp"
#include "control/forces/interface.hpp"

namespace stickinsect {

/// Lever arm (m) that converts torque errors into force errors (wrench.DEFAULT_LENGTH_SCALE).
constexpr double DEFAULT_LENGTH_SCALE = 0.02;

/// Throws InvalidInputError unless in_contact has one entry per foot, NonFiniteError if feet or
/// wrench hold NaN or infinity (wrench.check_inputs, same messages).
void check_inputs(const FootMatrix& feet, const Mask& in_contact, const Vector6& wrench);

/// Throws InvalidInputError unless ground_frame (^B R_I) is orthonormal to within the
/// reference's tolerances (np.allclose(R^T R, I, atol=1e-8) written out; wrench.check_ground_frame).
void check_ground_frame(const Matrix3& ground_frame);

/// length_scale (m) checked to be finite and > 0 (wrench.check_length_scale).
double check_length_scale(double length_scale);

/// Write (4.7) for scaled_feet (k x 3) into matrix (6 x 3k), in place (wrench.fill_grasp).
void fill_grasp(Eigen::Ref<Matrix> matrix, const FootMatrix& scaled_feet);

/// The matrix of (4.7), torque rows divided by length_scale: [[I_3 ... I_3], [p_1^ ... p_k^] / l]
/// (wrench.grasp_matrix), 6 x 3k.
Matrix grasp_matrix(const FootMatrix& feet, double length_scale = 1.0);

/// [sum f_i; sum p_i x f_i], the wrench ground forces put on the body (4.5-4.7).
Vector6 wrench_of_forces(const FootMatrix& feet, const FootMatrix& forces);

/// ||[sum f - f^B; (sum p x f - tau^B) / l]|| in N: how far the forces miss the wrench.
double wrench_residual(const FootMatrix& feet, const FootMatrix& forces, const Vector6& wrench,
                       double length_scale = DEFAULT_LENGTH_SCALE);

/// tau_B_i = -J_l_i^T f_i (4.11), N x 3 (one row per leg, in leg_velocity_indices order).
FootMatrix torques_from_forces(const std::vector<Matrix3>& leg_jacobians_body, const FootMatrix& forces);

}  // namespace stickinsect
