// No Python twin (the parts every file shares).
// Python's and numpy's text of numbers, so that the core's error messages equal the
// reference's word for word (the tests compare them).
#pragma once

#include <Eigen/Core>

#include <string>

namespace stickinsect {

/// repr(float(x)) as Python prints it: "0.5", "1e-05", "2.0", "nan", "-inf".
std::string python_repr(double x);
/// repr(list_of_floats): "[0.5, nan, 1.0]".
std::string python_list(const Eigen::VectorXd& x);
/// ndarray.tolist() of a matrix as Python prints it: "[[a, b], [c, d]]" (rows x cols).
std::string python_nested_list(const Eigen::Ref<const Eigen::MatrixXd>& matrix);
/// str(numpy_1d_float_array) with numpy's default print options: "[0.5  nan 0.  ]".
std::string numpy_str(const Eigen::VectorXd& x);
/// repr(str): "'swing'".
std::string python_str(const std::string& s);
/// repr of a tuple shape: "(6,)", "(5, 3)".
std::string python_shape(long rows);
std::string python_shape(long rows, long cols);

}  // namespace stickinsect
