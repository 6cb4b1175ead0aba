// What the bindings share: masks to and from numpy, and the core's results as dicts of arrays.
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include "contact_model.hpp"
#include "contact_state.hpp"
#include "force_distributor.hpp"
#include "walk.hpp"

namespace stickinsect {

/// A 1-D numpy array of bools (the argument type of a mask that must be one).
using BoolArray = nanobind::ndarray<const bool, nanobind::ndim<1>, nanobind::device::cpu>;

/// A numpy bool array as a Mask.
Mask to_mask(const BoolArray& array);
/// Any sequence of truthy values (a list, a numpy array) as a Mask.
Mask truthy_mask(nanobind::handle sequence);
/// A Mask as a numpy bool array.
nanobind::object mask_array(const Mask& mask);
/// A Distribution (control.forces.Distribution) as a dict of its fields.
nanobind::dict distribution_dict(const Distribution& distribution);
/// A contact model's StepResult (sim.physics.state.StepResult) as a dict, the new foot positions with it.
nanobind::dict step_result_dict(const StepResult& result);

/// The base pointers of a run's sample buffers (sim.history.History.buffers: a dict of C-contiguous
/// arrays, one per sim.history.RECORDED row), for Walk::run. The dict must outlive their use.
SampleBuffers sample_buffers(const nanobind::dict& buffers);

/// One step of a contact model from (q, v) (terms computed first; ``state`` is not modified).
const StepResult& step_from(ContactModel& model, const Vector& q, const Vector& v, const Vector& tau,
                            const ContactState& state, double dt, const Vector* external_force);
/// n chained steps in C++ (each from the last result's terms and state, as a walk does): the
/// mean wall time of one step (s), for benchmarks; no assertion uses it.
double benchmark_steps(ContactModel& model, const Vector& q, const Vector& v, const Vector& tau,
                       const ContactState& state, double dt, int n);

}  // namespace stickinsect
