#include "bind/arrays.hpp"

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <chrono>
#include <climits>
#include <string>
#include <type_traits>
#include <vector>

#include "common/errors.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace stickinsect {

namespace {

using Shape = std::vector<long>;
using DoubleArray = nb::ndarray<const double, nb::c_contig, nb::device::cpu>;

std::string shape_text(const Shape& shape) {
  std::string text = "(";
  for (std::size_t k = 0; k < shape.size(); ++k)
    text += (k ? ", " : "") + (shape[k] == ANY ? std::string("N") : std::to_string(shape[k]));
  return text + (shape.size() == 1 ? ",)" : ")");
}

/// str(value), as Python prints it ("float32" for a dtype).
std::string text_of(nb::handle value) {
  const nb::str text = nb::steal<nb::str>(PyObject_Str(value.ptr()));
  if (!text.is_valid()) throw nb::python_error();
  return text.c_str();
}

bool shape_matches(const Shape& shape, const Shape& expected) {
  if (shape.size() != expected.size()) return false;
  for (std::size_t k = 0; k < shape.size(); ++k)
    if (expected[k] != ANY && shape[k] != expected[k]) return false;
  return true;
}

/// numpy.asarray(value) of real numbers and of the expected shape, as a C-contiguous float64 array.
/// The messages are the reference's ("feet must have shape (N, 3), got (5, 2)").
DoubleArray real_array(nb::handle value, const char* name, const Shape& expected, const char* kind_of_array) {
  const std::string not_array = std::string(name) + " must be " + kind_of_array + " of shape " + shape_text(expected);
  nb::module_ numpy = nb::module_::import_("numpy");
  nb::object array;
  try {
    array = numpy.attr("asarray")(value);
  } catch (const nb::python_error&) {  // ragged, or no array at all: the type says what was given
    throw InvalidInputError(not_array + ", got " + std::string(nb::type_name(value.type()).c_str()));
  }
  nb::object dtype = array.attr("dtype");
  const std::string kind = nb::cast<std::string>(dtype.attr("kind"));
  if (kind != "b" && kind != "i" && kind != "u" && kind != "f")  // complex, strings, objects, dates
    throw InvalidInputError(not_array + ", got dtype " + text_of(dtype));
  const Shape shape = nb::cast<Shape>(array.attr("shape"));
  if (!shape_matches(shape, expected))
    throw InvalidInputError(std::string(name) + " must have shape " + shape_text(expected) + ", got " +
                            shape_text(shape));
  return nb::cast<DoubleArray>(numpy.attr("ascontiguousarray")(array, "dtype"_a = "float64"));
}

}  // namespace

Vector vector_argument(nb::handle value, const char* name, long size) {
  const DoubleArray array = real_array(value, name, {size}, "an array of real numbers");
  return Eigen::Map<const Vector>(array.data(), static_cast<Eigen::Index>(array.shape(0)));
}

Matrix matrix_argument(nb::handle value, const char* name, long rows, long cols) {
  const DoubleArray array = real_array(value, name, {rows, cols}, "an array of real numbers");
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(array.data(), static_cast<Eigen::Index>(array.shape(0)),
                                    static_cast<Eigen::Index>(array.shape(1)));
}

FootMatrix feet_argument(nb::handle value, const char* name, long rows) {
  const DoubleArray array = real_array(value, name, {rows, 3}, "an array of real numbers");
  return Eigen::Map<const FootMatrix>(array.data(), static_cast<Eigen::Index>(array.shape(0)), 3);
}

Mask mask_argument(nb::handle value, const char* name, long size) {
  const DoubleArray array = real_array(value, name, {size}, "a boolean (or 0/1) array");
  Mask mask(array.shape(0));
  for (std::size_t k = 0; k < mask.size(); ++k) mask[k] = array.data()[k] != 0.0;
  return mask;
}

void check_size(const char* name, long size, long expected) {
  if (size != expected)
    throw InvalidInputError(std::string(name) + " must have shape " + shape_text({expected}) + ", got " +
                            shape_text({size}));
}

long count_argument(long value, const char* name, long low, long high) {
  if (value < low || value > high)
    throw InvalidInputError(std::string(name) + " must be in [" + std::to_string(low) + ", " + std::to_string(high) +
                            "], got " + std::to_string(value));
  return value;
}

namespace {

/// One of a run's sample buffers: a writable C-contiguous numpy array of T, shape (R, *width)
/// with R >= rows. Not converted: the walk writes into it.
template <typename T>
T* sample_buffer(const nb::dict& buffers, const char* name, const Shape& width, long rows) {
  Shape expected{ANY};
  expected.insert(expected.end(), width.begin(), width.end());
  const std::string wanted = std::string("buffers['") + name + "'] must be a writable C-contiguous " +
                             (std::is_same_v<T, bool> ? "bool" : "float64") + " array of shape " +
                             shape_text(expected) + " with N >= " + std::to_string(rows);
  if (!buffers.contains(name)) throw InvalidInputError(wanted + ", got no such buffer");
  nb::handle value = buffers[name];
  nb::ndarray<T, nb::c_contig, nb::device::cpu> array;
  if (!nb::try_cast(value, array, false)) {
    if (!nb::hasattr(value, "dtype") || !nb::hasattr(value, "flags"))
      throw InvalidInputError(wanted + ", got " + std::string(nb::type_name(value.type()).c_str()));
    const auto flag = [&](const char* flag_name) {
      return PyObject_IsTrue(value.attr("flags").attr(flag_name).ptr()) == 1;
    };
    throw InvalidInputError(wanted + ", got dtype " + text_of(value.attr("dtype")) +
                            (flag("c_contiguous") ? "" : ", not C-contiguous") +
                            (flag("writeable") ? "" : ", read-only"));
  }
  Shape shape(array.ndim());
  for (std::size_t k = 0; k < shape.size(); ++k) shape[k] = static_cast<long>(array.shape(k));
  if (!shape_matches(shape, expected) || shape[0] < rows)
    throw InvalidInputError(wanted + ", got " + shape_text(shape));
  return array.data();
}

}  // namespace

long at_most(long value, const char* name, long high) {
  if (value < INT_MIN) return count_argument(value, name, INT_MIN, high);  // the core takes an int
  if (value > high)
    throw InvalidInputError(std::string(name) + " must be <= " + std::to_string(high) + ", got " +
                            std::to_string(value));
  return value;
}

SampleBuffers sample_buffers(nb::handle buffers, const Robot& robot, long rows) {
  if (!nb::isinstance<nb::dict>(buffers))
    throw InvalidInputError("buffers must be a dict of arrays (sim.history.History.buffers), got " +
                            std::string(nb::type_name(buffers.type()).c_str()));
  const nb::dict b = nb::borrow<nb::dict>(buffers);
  const long n = robot.n_feet;
  return SampleBuffers{sample_buffer<double>(b, "time", {}, rows),
                       sample_buffer<double>(b, "q", {robot.nq}, rows),
                       sample_buffer<double>(b, "v", {robot.nv}, rows),
                       sample_buffer<double>(b, "phases", {n}, rows),
                       sample_buffer<double>(b, "contact_forces", {n, 3}, rows),
                       sample_buffer<double>(b, "foot_positions", {n, 3}, rows),
                       sample_buffer<double>(b, "foot_positions_body", {n, 3}, rows),
                       sample_buffer<double>(b, "desired_foot_positions_body", {n, 3}, rows),
                       sample_buffer<double>(b, "euler_zyx", {3}, rows),
                       sample_buffer<double>(b, "push_force", {3}, rows),
                       sample_buffer<double>(b, "r", {}, rows),
                       sample_buffer<bool>(b, "in_stance", {n}, rows),
                       sample_buffer<bool>(b, "in_contact", {n}, rows),
                       sample_buffer<bool>(b, "sliding", {n}, rows)};
}

nb::object mask_array(const Mask& mask) {
  bool* data = new bool[mask.size() ? mask.size() : 1];
  for (size_t k = 0; k < mask.size(); ++k) data[k] = mask[k];
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<bool*>(p); });
  return nb::cast(nb::ndarray<nb::numpy, bool, nb::ndim<1>>(data, {mask.size()}, owner), nb::rv_policy::reference);
}

nb::dict distribution_dict(const Distribution& d) {
  nb::dict out;
  out["forces"] = d.forces;
  out["legs_dropped"] = d.legs_dropped;
  out["dropped_mask"] = mask_array(d.dropped_mask);
  out["residual"] = d.residual;
  out["method"] = d.method;
  out["status"] = d.status;
  out["iterations"] = d.iterations;
  out["fallback_used"] = d.fallback_used;
  return out;
}

nb::dict step_result_dict(const StepResult& result) {
  nb::dict out;
  out["q"] = result.q;
  out["v"] = result.v;
  out["state"] = nb::cast(result.state, nb::rv_policy::copy);
  out["forces"] = result.forces;
  out["impulses"] = result.impulses;
  out["touchdowns"] = mask_array(result.touchdowns);
  out["liftoffs"] = mask_array(result.liftoffs);
  out["slips"] = mask_array(result.slips);
  out["substeps"] = result.substeps;
  out["foot_positions"] = result.terms.foot_positions;
  return out;
}

const StepResult& step_from(ContactModel& model, const Robot& robot, nb::handle q, nb::handle v, nb::handle tau,
                            const ContactState& state, double dt, nb::handle external_force) {
  ModelTerms terms;
  model.compute_terms(vector_argument(q, "q", robot.nq), vector_argument(v, "v", robot.nv), terms);
  const std::optional<Vector> external = optional_argument(external_force, vector_argument, "external_force", ANY);
  ContactState current = state;
  return model.step(terms, vector_argument(tau, "tau", ANY), current, dt, external ? &*external : nullptr);
}

double benchmark_steps(ContactModel& model, const Robot& robot, nb::handle q, nb::handle v, nb::handle tau,
                       const ContactState& state, double dt, long n) {
  count_argument(n, "n", 1, MAX_BENCHMARK_STEPS);
  ModelTerms terms;
  model.compute_terms(vector_argument(q, "q", robot.nq), vector_argument(v, "v", robot.nv), terms);
  const Vector torque = vector_argument(tau, "tau", ANY);
  ContactState current = state;
  const ModelTerms* start = &terms;
  const auto begin = std::chrono::steady_clock::now();
  for (long k = 0; k < n; ++k) start = &model.step(*start, torque, current, dt).terms;
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - begin;
  return elapsed.count() / static_cast<double>(n);
}

}  // namespace stickinsect
