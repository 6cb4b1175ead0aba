// Binding of the batched worlds (sim/batch.hpp): a pool of C++ threads that runs many walks' steps
// with the GIL released. A world's error stays with that world: run() returns the indices that
// failed and raise_error(i) raises world i's error as the Python class (bind/errors.cpp).
#include <nanobind/stl/vector.h>

#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "bind/arrays.hpp"
#include "bind/bindings.hpp"
#include "common/errors.hpp"
#include "sim/batch.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace stickinsect {

namespace {

/// The pool and the errors of its last round (one round at a time: run() holds the lock).
struct BatchRunner {
  explicit BatchRunner(int threads) : pool(threads) {}
  WorkerPool pool;
  std::vector<std::exception_ptr> errors;
  std::mutex running;
};

void check_per_world(std::size_t size, std::size_t n, const char* name) {
  if (size != n)
    throw InvalidInputError(std::string(name) + " must have one entry per walk (" + std::to_string(n) + "), got " +
                            std::to_string(size));
}

}  // namespace

void bind_batch(nb::module_& m) {
  m.attr("MAX_THREADS") = MAX_THREADS;
  nb::class_<BatchRunner>(m, "Batch", "Many walks stepped together on a pool of C++ threads (sim.batch.Batch).")
      .def(
          "__init__",
          [](BatchRunner* self, long threads) {
            new (self) BatchRunner(static_cast<int>(count_argument(threads, "threads", 1, MAX_THREADS)));
          },
          "threads"_a, "A pool of ``threads`` threads (at most MAX_THREADS), the calling one included.")
      .def_prop_ro("threads", [](const BatchRunner& b) { return b.pool.threads(); })
      .def(
          "run",
          [](BatchRunner& batch, nb::list walks, nb::list buffers, long max_samples, const std::vector<long>& n_steps,
             const std::vector<long>& steady_from) {
            const std::size_t n = nb::len(walks);
            check_per_world(nb::len(buffers), n, "buffers");
            check_per_world(n_steps.size(), n, "n_steps");
            check_per_world(steady_from.size(), n, "steady_from");
            std::vector<WalkTask> tasks;
            tasks.reserve(n);
            std::set<Walk*> distinct;
            std::set<const double*> outputs;
            for (std::size_t i = 0; i < n; ++i) {
              if (!nb::isinstance<Walk>(walks[i]))
                throw InvalidInputError("walks[" + std::to_string(i) + "] must be a Walk, got " +
                                        std::string(nb::type_name(walks[i].type()).c_str()));
              Walk* walk = nb::cast<Walk*>(walks[i]);
              if (!distinct.insert(walk).second)  // two threads on one world would race
                throw InvalidInputError("walk " + std::to_string(i) + " appears twice in the batch");
              const long rows = walk->rows_needed(max_samples, n_steps[i], steady_from[i]);
              tasks.push_back(WalkTask{walk, sample_buffers(buffers[i], walk->robot(), rows), max_samples, n_steps[i],
                                       steady_from[i]});
              if (!outputs.insert(tasks.back().buffers.time).second)  // two threads writing one buffer would race
                throw InvalidInputError("buffers " + std::to_string(i) + " are another walk's in the batch");
            }
            std::vector<std::exception_ptr> errors;
            {
              nb::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(batch.running);
              errors = run_walks(batch.pool, tasks);
            }
            batch.errors = std::move(errors);
            std::vector<int> failed;
            for (std::size_t i = 0; i < n; ++i)
              if (batch.errors[i]) failed.push_back(static_cast<int>(i));
            return failed;
          },
          "walks"_a, "buffers"_a, "max_samples"_a, "n_steps"_a, "steady_from"_a,
          "Walk.run(buffers[i], max_samples, n_steps[i], steady_from[i]) for every walk, on the pool with the GIL "
          "released; returns the indices of the walks that raised (raise_error(i) raises walk i's error).")
      .def(
          "raise_error",
          [](const BatchRunner& batch, long i) {
            if (i < 0 || i >= static_cast<long>(batch.errors.size()) || !batch.errors[i])
              throw InvalidInputError("walk " + std::to_string(i) + " raised no error in the last run");
            std::rethrow_exception(batch.errors[i]);
          },
          "index"_a, "Raise the error walk ``index`` raised in the last run (as the Python backend's class).");
}

}  // namespace stickinsect
