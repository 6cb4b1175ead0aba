// No Python twin (the bindings).
// What the bindings share: the checked conversion of array arguments, masks to and from numpy,
// and the core's results as dicts of arrays.
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <optional>

#include "control/forces/interface.hpp"
#include "sim/physics/contact_model.hpp"
#include "sim/physics/state.hpp"
#include "sim/simulation.hpp"

namespace stickinsect {

// Array arguments arrive as any object and are converted here, so that a wrong one raises
// InvalidInputError naming the argument, the shape expected and the one given (nanobind's own
// conversion would raise a TypeError naming neither, and a size it cannot know would reach the
// core unchecked). Accepted: anything numpy.asarray makes an array of real numbers (bool,
// integer or float dtype, any order, a list); refused: other dtypes, other shapes, non-arrays.

/// A dimension of any length in an expected shape (printed as N).
constexpr long ANY = -1;
/// The most feet (or legs) the core takes: its contact sets are 32-bit masks (sim/physics/cartesian.hpp), and
/// the robots have 4 or 6.
constexpr long MAX_FEET = 31;

/// ``value`` as a vector of ``size`` entries (ANY: any number).
Vector vector_argument(nanobind::handle value, const char* name, long size);
/// ``value`` as a rows x cols matrix (ANY where any length goes).
Matrix matrix_argument(nanobind::handle value, const char* name, long rows, long cols);
/// ``value`` as per-foot rows of shape (rows, 3).
FootMatrix feet_argument(nanobind::handle value, const char* name, long rows = ANY);
/// ``value`` as a Mask of ``size`` entries (ANY: any number), true where nonzero.
Mask mask_argument(nanobind::handle value, const char* name, long size = ANY);
/// None as nullopt, anything else as Convert(value, name, sizes...) does.
template <typename Convert, typename... Sizes>
auto optional_argument(nanobind::handle value, Convert convert, const char* name, Sizes... sizes)
    -> std::optional<decltype(convert(value, name, sizes...))> {
  if (value.is_none()) return std::nullopt;
  return convert(value, name, sizes...);
}
/// A binding of function(a, b) on two per-foot arrays that must have the same rows.
template <typename Function>
auto on_paired_feet(Function function, const char* first, const char* second) {
  return [=](nanobind::handle a, nanobind::handle b) {
    const FootMatrix x = feet_argument(a, first);
    return function(x, feet_argument(b, second, x.rows()));
  };
}
/// Refuse an Eigen-typed argument (where nanobind's conversion is kept for speed) of the wrong size.
void check_size(const char* name, long size, long expected);
/// Refuse a count outside [low, high] (a size a caller chooses: legs, threads, steps).
long count_argument(long value, const char* name, long low, long high);
/// Refuse a count above ``high`` (where the core checks the lower bound with the reference's message).
long at_most(long value, const char* name, long high);
/// A Mask as a numpy bool array.
nanobind::object mask_array(const Mask& mask);
/// A Distribution (control.forces.Distribution) as a dict of its fields.
nanobind::dict distribution_dict(const Distribution& distribution);
/// A contact model's StepResult (sim.physics.state.StepResult) as a dict, the new foot positions with it.
nanobind::dict step_result_dict(const StepResult& result);

/// The base pointers of a run's sample buffers (sim.history.History.buffers: a dict of
/// C-contiguous, writable numpy arrays, one per sim.history.RECORDED row, each of ``rows`` rows at
/// least and of the robot's widths), for Walk::run. The dict must outlive their use.
SampleBuffers sample_buffers(nanobind::handle buffers, const Robot& robot, long rows);

/// One step of a contact model of ``robot`` from (q, v) (terms computed first; ``state`` is not
/// modified; the step checks tau, external_force (None: none) and the state).
const StepResult& step_from(ContactModel& model, const Robot& robot, nanobind::handle q, nanobind::handle v,
                            nanobind::handle tau, const ContactState& state, double dt,
                            nanobind::handle external_force);
/// The most steps benchmark_steps takes (a bound, so that a call returns).
constexpr long MAX_BENCHMARK_STEPS = 1'000'000;
/// n chained steps in C++ (each from the last result's terms and state, as a walk does): the
/// mean wall time of one step (s), for benchmarks; no assertion uses it.
double benchmark_steps(ContactModel& model, const Robot& robot, nanobind::handle q, nanobind::handle v,
                       nanobind::handle tau, const ContactState& state, double dt, long n);

}  // namespace stickinsect
