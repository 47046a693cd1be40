// The second part of a sweep: jobs 0..count-1 run on a few threads while the calling thread
// alone collects their results (and so alone writes files). A job's result may depend only on
// its number, never on the thread that ran it or on the order: then the results are the same
// bit for bit whatever the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

namespace formsim {

template <typename Result>
class WorkerPool {
 public:
  /// `threads` 0 means one per core; never more threads than jobs. `stop` (may be null) asks
  /// the pool to stop from outside, e.g. set by SIGINT.
  WorkerPool(std::size_t threads, std::size_t count, const std::atomic<bool>* stop = nullptr)
      : count_(count), stop_(stop) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    threads_ = count == 0 ? 0 : std::min(threads, count);
  }
  ~WorkerPool() { halt(); }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  std::size_t threads() const { return threads_; }

  /// True once halted or stopped from outside: no new job starts, and a long job should check
  /// it and give up.
  bool stopping() const { return halt_.load() || (stop_ && stop_->load()); }

  /// Starts the workers; each repeatedly takes the next job number k and runs `job(k)`, until
  /// none is left or the pool is stopping.
  void start(std::function<Result(std::size_t)> job) {
    job_ = std::move(job);
    running_ = threads_;
    for (std::size_t w = 0; w < threads_; ++w) workers_.emplace_back([this] { work(); });
  }

  /// Waits up to `timeout` for results and returns those ready, in the order they finished.
  /// `finished` becomes true once every worker has exited and all results were returned.
  std::vector<Result> collect(std::chrono::milliseconds timeout, bool& finished) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait_for(lock, timeout, [&] { return !queue_.empty() || running_ == 0; });
    std::vector<Result> out(std::make_move_iterator(queue_.begin()),
                            std::make_move_iterator(queue_.end()));
    queue_.clear();
    finished = running_ == 0;
    space_.notify_all();
    return out;
  }

  /// Stops the pool and waits for the workers (a job in flight runs to its end or gives up).
  /// A job's exception is dropped: halt() runs from the destructor too.
  void halt() {
    halt_ = true;
    space_.notify_all();
    joinWorkers();
  }

  /// Waits for the workers to run out of jobs. A job that threw stopped the pool (no new job
  /// started); its exception (the first, if several threw) is rethrown here.
  void join() {
    joinWorkers();
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
  }

 private:
  void joinWorkers() {
    for (std::thread& t : workers_) t.join();
    workers_.clear();
  }

  void work() {
    while (!stopping()) {
      const std::size_t k = next_.fetch_add(1);
      if (k >= count_) break;
      std::optional<Result> r;
      try {
        r.emplace(job_(k));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!failure_) failure_ = std::current_exception();
        halt_ = true;
        space_.notify_all();
        break;
      }
      std::unique_lock<std::mutex> lock(mutex_);
      // Backpressure: workers finishing short runs faster than the collector journals them
      // (one fdatasync each) would otherwise queue without bound, and a stop would wait for
      // the whole backlog. The timeout notices a stop from outside, which notifies nobody.
      while (queue_.size() >= maxQueued() && !stopping())
        space_.wait_for(lock, std::chrono::milliseconds(100));
      queue_.push_back(std::move(*r));
      ready_.notify_one();
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    --running_;
    ready_.notify_one();
  }

  // Finished results waiting for the collector, at most: a few per worker.
  std::size_t maxQueued() const { return 4 * std::max<std::size_t>(threads_, 1); }

  std::size_t count_ = 0;
  std::size_t threads_ = 0;
  const std::atomic<bool>* stop_ = nullptr;
  std::atomic<bool> halt_{false};
  std::atomic<std::size_t> next_{0};
  std::function<Result(std::size_t)> job_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::condition_variable space_;
  std::deque<Result> queue_;
  std::size_t running_ = 0;
  std::exception_ptr failure_;  // the first job's exception, for join()
  std::vector<std::thread> workers_;
};

}  // namespace formsim
