// Python twin: sim/batch.py.
// Batched worlds: many independent walks (sim/simulation.hpp) stepped together by a small pool of C++
// threads (sim/batch.py's Batch). One task per world: a world's walk, its controller, its
// contact model and its pinocchio::Data belong to it alone; the robot (the pinocchio::Model) is
// shared read-only. So the result of a world does not depend on the thread that ran it or on
// the other worlds: the same as the walk run alone, bit for bit.
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "sim/simulation.hpp"

namespace stickinsect {

/// The most threads a pool takes (a bound on what a caller asks; machines have far fewer cores).
constexpr int MAX_THREADS = 1024;

/// A fixed pool of threads that runs job(0) ... job(n - 1), each index once, and returns when
/// all are done. The calling thread is one of the ``threads``: a pool of one runs in the caller.
class WorkerPool {
 public:
  /// Raises InvalidInputError if threads is outside [1, MAX_THREADS], and CoreError if a thread
  /// cannot be started (the threads already started are stopped and joined first).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Run job(i) for every i in [0, n) across the threads (the next free thread takes the next
  /// index). job must not throw: a task's error belongs to its task (see run_walks).
  void run(int n, const std::function<void(int)>& job);
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  void work();      ///< a worker thread: wait for a round, take indices until none is left
  void take_all();  ///< take indices of the current round until none is left
  void stop();      ///< wake every worker to return, and join them

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};
  int busy_ = 0;    ///< workers still in the current round
  long round_ = 0;  ///< incremented per run(): a worker joins each round once
  bool stopping_ = false;
};

/// One world's share of a round: run its walk until max_samples samples, step n_steps or a fall.
struct WalkTask {
  Walk* walk;
  SampleBuffers buffers;
  long max_samples;
  long n_steps;
  long steady_from;
};

/// Run every task's Walk::run on the pool; returns each task's error (null where it ran without
/// one), the walk left as Walk::run leaves it on that error. The walks must be distinct.
std::vector<std::exception_ptr> run_walks(WorkerPool& pool, const std::vector<WalkTask>& tasks);

}  // namespace stickinsect
