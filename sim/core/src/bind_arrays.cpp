#include "bind_arrays.hpp"

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>

#include <chrono>

namespace nb = nanobind;

namespace stickinsect {

Mask to_mask(const BoolArray& array) {
  Mask mask(array.shape(0));
  for (size_t k = 0; k < mask.size(); ++k) mask[k] = array(k);
  return mask;
}

Mask truthy_mask(nb::handle sequence) {
  Mask mask;
  for (nb::handle item : sequence) {
    const int truth = PyObject_IsTrue(item.ptr());
    if (truth < 0) throw nb::python_error();
    mask.push_back(truth == 1);
  }
  return mask;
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

const StepResult& step_from(ContactModel& model, const Vector& q, const Vector& v, const Vector& tau,
                            const ContactState& state, double dt, const Vector* external_force) {
  ModelTerms terms;
  model.compute_terms(q, v, terms);
  ContactState current = state;
  return model.step(terms, tau, current, dt, external_force);
}

double benchmark_steps(ContactModel& model, const Vector& q, const Vector& v, const Vector& tau,
                       const ContactState& state, double dt, int n) {
  ModelTerms terms;
  model.compute_terms(q, v, terms);
  ContactState current = state;
  const ModelTerms* start = &terms;
  const auto begin = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) start = &model.step(*start, tau, current, dt).terms;
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - begin;
  return elapsed.count() / n;
}

}  // namespace stickinsect
