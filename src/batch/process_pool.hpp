// Runs jobs 0..count-1 each in its own child process, a few at a time, from the calling thread
// (docs/batch.md, "One bad run fails that run only"). A job that aborts (Box2D's b2Assert calls
// abort() in Debian's libbox2d), is killed, or outlives its wall-clock limit ends only its child;
// the parent turns every end into a result. Same collect()/join() interface as WorkerPool, so
// the sweep's collector does not know which one runs its jobs.
//
// The parent must have no other threads when it forks (only the fork-safe parts of the C
// library are then needed in the child); the sweep uses this pool instead of the thread pool,
// never beside it.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/child_process.hpp"

namespace formsim {

/// How a child ended (exit code, signal, time limit, wall time from fork to end) and what it
/// left behind.
struct ChildEnd : ChildExit {
  std::string payload;      ///< what the job wrote (complete only when exited with 0)
  std::string stderr_tail;  ///< the last line the child wrote to stderr (e.g. an assertion)
};

struct ProcessLimits {
  double time_limit = 0.0;            ///< wall seconds per job, 0 = none; the child is SIGKILLed
  std::uint64_t memory_limit_mb = 0;  ///< address space per child (RLIMIT_AS), 0 = none
};

class ProcessPool {
 public:
  using Job = std::function<std::string(std::size_t)>;  ///< runs in the child

  ProcessPool(std::size_t processes, std::size_t count, ProcessLimits limits,
              const std::atomic<bool>* stop = nullptr);
  ~ProcessPool();
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  void start(Job job) { job_ = std::move(job); }

  /// Starts children up to the process count, waits up to `timeout` for ends and returns them
  /// (job number and end) in the order they ended. `finished` becomes true once no job is left
  /// to start (or a stop was asked) and every child has been reaped; on a stop the children
  /// still running are killed and not returned.
  std::vector<std::pair<std::size_t, ChildEnd>> collect(std::chrono::milliseconds timeout,
                                                        bool& finished);

  bool stopping() const { return stop_ && stop_->load(); }

 private:
  struct Child;
  void spawn(std::size_t k);

  std::size_t processes_ = 1;
  std::size_t count_ = 0;
  std::size_t next_ = 0;
  ProcessLimits limits_;
  const std::atomic<bool>* stop_ = nullptr;
  Job job_;
  std::vector<std::unique_ptr<Child>> running_;  // each kills and reaps its child when dropped
};

}  // namespace formsim
