// No Python twin (the parts every file shares).
// The core's shared aliases of Eigen and std types: one declaration, included by every part
// (no Python twin: numpy arrays and lists of bool are their Python side).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace stickinsect {

using Vector = Eigen::VectorXd;   ///< A dynamic column of doubles (a 1-d numpy array).
using Matrix = Eigen::MatrixXd;   ///< A dynamic matrix of doubles.
using Vector3 = Eigen::Vector3d;  ///< A point or direction in 3-d.
using Matrix3 = Eigen::Matrix3d;  ///< A 3 x 3 matrix (a rotation, a leg Jacobian block).
/// N x 3 per-foot rows, row-major like the numpy arrays of the reference.
using FootMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Mask = std::vector<bool>;  ///< One flag per leg (a contact set, a swing set).

}  // namespace stickinsect
