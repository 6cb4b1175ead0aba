// Python's and numpy's text of numbers, so that the core's error messages equal the
// reference's (the tests compare them).
#include "common/python_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace stickinsect {

namespace {

/// The shortest round-trip digits of |x| and the decimal point's position: |x| = 0.d1d2... 10^decpt.
void shortest_digits(double x, std::string& digits, int& decpt) {
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof(buffer), std::fabs(x), std::chars_format::scientific);
  std::string text(buffer, result.ptr);
  const auto e = text.find('e');
  const std::string mantissa = text.substr(0, e);
  const int exponent = std::stoi(text.substr(e + 1));
  digits.clear();
  for (char c : mantissa)
    if (c != '.') digits += c;
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  decpt = exponent + 1;
}

/// Positional digits with the point placed; no trailing zeros; "" after the point if integral.
void place_point(const std::string& digits, int decpt, std::string& int_part, std::string& frac_part) {
  const int n = static_cast<int>(digits.size());
  if (digits == "0") {
    int_part = "0";
    frac_part.clear();
  } else if (decpt <= 0) {
    int_part = "0";
    frac_part = std::string(-decpt, '0') + digits;
  } else if (decpt >= n) {
    int_part = digits + std::string(decpt - n, '0');
    frac_part.clear();
  } else {
    int_part = digits.substr(0, decpt);
    frac_part = digits.substr(decpt);
  }
}

/// numpy's dragon4_positional(x, precision=8, unique=True, trim='.') split at the point.
void positional(double x, std::string& int_part, std::string& frac_part) {
  std::string digits;
  int decpt = 0;
  shortest_digits(x, digits, decpt);
  place_point(digits, decpt, int_part, frac_part);
  if (frac_part.size() > 8) {  // the precision cuts the unique digits: round the exact value
    char buffer[512];
    std::snprintf(buffer, sizeof(buffer), "%.8f", std::fabs(x));
    std::string text(buffer);
    const auto dot = text.find('.');
    int_part = text.substr(0, dot);
    frac_part = text.substr(dot + 1);
    while (!frac_part.empty() && frac_part.back() == '0') frac_part.pop_back();
  }
  if (std::signbit(x)) int_part = "-" + int_part;
}

/// numpy's dragon4_scientific(x, precision=8, unique=True, trim='.'): int, fraction, exponent.
void scientific(double x, std::string& int_part, std::string& frac_part, int& exponent) {
  std::string digits;
  int decpt = 0;
  shortest_digits(x, digits, decpt);
  exponent = digits == "0" ? 0 : decpt - 1;
  int_part = digits.substr(0, 1);
  frac_part = digits.substr(1);
  if (frac_part.size() > 8) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.8e", std::fabs(x));
    std::string text(buffer);
    const auto dot = text.find('.');
    const auto e = text.find('e');
    int_part = text.substr(0, dot);
    frac_part = text.substr(dot + 1, e - dot - 1);
    exponent = std::stoi(text.substr(e + 1));
    while (!frac_part.empty() && frac_part.back() == '0') frac_part.pop_back();
  }
  if (std::signbit(x)) int_part = "-" + int_part;
}

std::string exponent_text(int exponent, int width) {
  std::string digits = std::to_string(std::abs(exponent));
  if (static_cast<int>(digits.size()) < width) digits = std::string(width - digits.size(), '0') + digits;
  return (exponent < 0 ? "-" : "+") + digits;
}

}  // namespace

std::string python_repr(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::string digits;
  int decpt = 0;
  shortest_digits(x, digits, decpt);
  std::string out = std::signbit(x) ? "-" : "";
  if (digits == "0") return out + "0.0";
  if (decpt <= -4 || decpt > 16) {  // float_repr_style 'short', mode 'r'
    out += digits.substr(0, 1);
    if (digits.size() > 1) out += "." + digits.substr(1);
    return out + "e" + exponent_text(decpt - 1, 2);
  }
  std::string int_part, frac_part;
  place_point(digits, decpt, int_part, frac_part);
  return out + int_part + "." + (frac_part.empty() ? "0" : frac_part);
}

std::string python_list(const Eigen::VectorXd& x) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < x.size(); ++i) out += (i ? ", " : "") + python_repr(x[i]);
  return out + "]";
}

std::string numpy_str(const Eigen::VectorXd& x) {
  // numpy.core.arrayprint.FloatingFormat with the default options (precision 8, 'maxprec').
  std::vector<double> finite, abs_non_zero;
  bool has_nonfinite = false, neginf = false;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (std::isfinite(x[i])) {
      finite.push_back(x[i]);
      if (x[i] != 0.0) abs_non_zero.push_back(std::fabs(x[i]));
    } else {
      has_nonfinite = true;
      if (std::isinf(x[i]) && x[i] < 0) neginf = true;
    }
  }
  bool exp_format = false;
  if (!abs_non_zero.empty()) {
    const double max_val = *std::max_element(abs_non_zero.begin(), abs_non_zero.end());
    const double min_val = *std::min_element(abs_non_zero.begin(), abs_non_zero.end());
    exp_format = max_val >= 1e8 || min_val < 0.0001 || max_val / min_val > 1000.0;
  }
  std::vector<std::string> ints(finite.size()), fracs(finite.size());
  std::vector<int> exps(finite.size(), 0);
  int pad_left = 0, pad_right = 0, precision = 0, exp_size = 0;
  for (std::size_t i = 0; i < finite.size(); ++i) {
    if (exp_format) {
      scientific(finite[i], ints[i], fracs[i], exps[i]);
      exp_size = std::max(exp_size, static_cast<int>(std::to_string(std::abs(exps[i])).size()));
    } else {
      positional(finite[i], ints[i], fracs[i]);
    }
    pad_left = std::max(pad_left, static_cast<int>(ints[i].size()));
    precision = std::max(precision, static_cast<int>(fracs[i].size()));
  }
  if (exp_format) {
    exp_size = std::max(exp_size, 2);
    pad_right = exp_size + 2 + precision;
  } else {
    pad_right = precision;
  }
  if (has_nonfinite) {
    const int offset = pad_right + 1;
    pad_left = std::max({pad_left, 3 - offset, 3 + (neginf ? 1 : 0) - offset});
  }
  // numpy's _formatArray for one axis: words joined by " ", wrapped at 75 columns with a
  // one-space hanging indent.
  const std::string hanging_indent = " ";
  const std::size_t elem_width = 75 - 1;
  std::string s, line = hanging_indent;
  std::size_t k = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    std::string word;
    if (std::isfinite(x[i])) {
      word = std::string(std::max(0, pad_left - static_cast<int>(ints[k].size())), ' ') + ints[k] + ".";
      if (exp_format) {
        word += fracs[k] + std::string(precision - fracs[k].size(), '0') + "e" + exponent_text(exps[k], exp_size);
      } else {
        word += fracs[k] + std::string(pad_right - fracs[k].size(), ' ');
      }
      ++k;
    } else {
      const std::string name = std::isnan(x[i]) ? "nan" : (x[i] > 0 ? "inf" : "-inf");
      word = std::string(std::max(0, pad_left + pad_right + 1 - static_cast<int>(name.size())), ' ') + name;
    }
    if (line.size() + word.size() > elem_width && line.size() > hanging_indent.size()) {  // _extendLine
      const auto end = line.find_last_not_of(' ');
      s += line.substr(0, end == std::string::npos ? 0 : end + 1) + "\n";
      line = hanging_indent;
    }
    line += word;
    if (i + 1 < x.size()) line += " ";
  }
  s += line;
  return "[" + s.substr(hanging_indent.size()) + "]";
}

std::string python_str(const std::string& s) {
  const bool has_single = s.find('\'') != std::string::npos;
  const bool has_double = s.find('"') != std::string::npos;
  const char quote = has_single && !has_double ? '"' : '\'';
  std::string out(1, quote);
  for (char c : s) {
    if (c == '\\')
      out += "\\\\";
    else if (c == quote)
      out += std::string("\\") + quote;
    else if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else if (c == '\r')
      out += "\\r";
    else
      out += c;
  }
  return out + quote;
}

std::string python_nested_list(const Eigen::Ref<const Eigen::MatrixXd>& matrix) {
  std::string out = "[";
  for (Eigen::Index r = 0; r < matrix.rows(); ++r) {
    if (r) out += ", ";
    out += "[";
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) {
      if (c) out += ", ";
      out += python_repr(matrix(r, c));
    }
    out += "]";
  }
  return out + "]";
}

std::string python_shape(long rows) { return "(" + std::to_string(rows) + ",)"; }

std::string python_shape(long rows, long cols) {
  return "(" + std::to_string(rows) + ", " + std::to_string(cols) + ")";
}

}  // namespace stickinsect
