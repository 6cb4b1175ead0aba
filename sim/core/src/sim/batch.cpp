#include "sim/batch.hpp"

#include <string>
#include <system_error>

#include "common/errors.hpp"

namespace stickinsect {

WorkerPool::WorkerPool(int threads) {
  if (threads < 1 || threads > MAX_THREADS)
    throw InvalidInputError("threads must be in [1, " + std::to_string(MAX_THREADS) + "], got " +
                            std::to_string(threads));
  workers_.reserve(threads - 1);
  for (int k = 1; k < threads; ++k) {
    try {
      workers_.emplace_back([this] { work(); });
    } catch (const std::system_error& error) {
      // No destructor runs for a constructor that throws: the started threads, waiting on wake_,
      // must be stopped here (left alone they block the condition variable's destruction).
      const std::size_t started = workers_.size();
      stop();
      throw CoreError("thread " + std::to_string(k + 1) + " of " + std::to_string(threads) + " could not be started (" +
                      error.what() + "); the " + std::to_string(started) + " started were stopped");
    }
  }
}

WorkerPool::~WorkerPool() { stop(); }

void WorkerPool::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
  workers_.clear();
}

void WorkerPool::take_all() {
  for (int i = next_.fetch_add(1); i < n_; i = next_.fetch_add(1)) (*job_)(i);
}

void WorkerPool::work() {
  long seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || round_ != seen; });
      if (stopping_) return;
      seen = round_;
    }
    take_all();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --busy_;
    }
    done_.notify_one();
  }
}

void WorkerPool::run(int n, const std::function<void(int)>& job) {
  if (n <= 0) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    n_ = n;
    next_.store(0);
    busy_ = static_cast<int>(workers_.size());
    ++round_;
  }
  wake_.notify_all();
  take_all();  // the caller works too
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return busy_ == 0; });  // every worker has left the round: job_ may go
  job_ = nullptr;
}

std::vector<std::exception_ptr> run_walks(WorkerPool& pool, const std::vector<WalkTask>& tasks) {
  std::vector<std::exception_ptr> errors(tasks.size());
  pool.run(static_cast<int>(tasks.size()), [&](int i) {
    const WalkTask& task = tasks[i];
    try {
      task.walk->run(task.buffers, task.max_samples, task.n_steps, task.steady_from);
    } catch (...) {  // the world's own: the caller raises it for that world, the others go on
      errors[i] = std::current_exception();
    }
  });
  return errors;
}

}  // namespace stickinsect
