#include "batch/process_pool.hpp"

#include <algorithm>
#include <thread>

namespace formsim {

struct ProcessPool::Child {
  Child(std::size_t job, const ChildOptions& options, const ChildProcess::Body& body)
      : k(job), process(options, body) {}
  std::size_t k;
  ChildProcess process;
};

ProcessPool::ProcessPool(std::size_t processes, std::size_t count, ProcessLimits limits,
                         const std::atomic<bool>* stop)
    : count_(count), limits_(limits), stop_(stop) {
  if (processes == 0) processes = std::max(1u, std::thread::hardware_concurrency());
  processes_ = processes;
}

ProcessPool::~ProcessPool() = default;

void ProcessPool::spawn(std::size_t k) {
  ChildOptions options;
  // Its last stderr line tells why a run crashed (Box2D's assertion); stdout stays the user's.
  options.stderr_to = ChildStream::capture;
  // A Ctrl-C reaches the whole process group; the parent decides what becomes of the runs.
  options.ignore_sigint = true;
  options.memory_limit_mb = limits_.memory_limit_mb;
  options.time_limit = limits_.time_limit;
  running_.push_back(std::make_unique<Child>(k, options, [this, k](PayloadWriter& out) {
    // A failed write means the parent stopped listening: nobody sees this exit code.
    out.write(job_(k));
    return 0;
  }));
}

std::vector<std::pair<std::size_t, ChildEnd>> ProcessPool::collect(
    std::chrono::milliseconds timeout, bool& finished) {
  std::vector<std::pair<std::size_t, ChildEnd>> ended;
  finished = false;
  if (stopping()) {
    running_.clear();
    finished = true;
    return ended;
  }
  while (running_.size() < processes_ && next_ < count_) spawn(next_++);
  if (running_.empty()) {
    finished = true;
    return ended;
  }
  std::vector<ChildProcess*> children;
  for (const auto& c : running_) children.push_back(&c->process);
  // Short waits so that a time limit and a stop are noticed within 50 ms.
  ChildProcess::waitForOutput(children, std::min(timeout, std::chrono::milliseconds(50)));
  for (auto it = running_.begin(); it != running_.end();) {
    ChildProcess& p = (*it)->process;
    if (!p.update()) {
      ++it;
      continue;
    }
    ended.emplace_back((*it)->k, ChildEnd{p.result(), p.takePayload(), p.stderrTail()});
    it = running_.erase(it);
  }
  // Refill the freed slots now: the caller journals the ended runs (an fdatasync each) before
  // it calls again, and the children need not wait for that.
  while (running_.size() < processes_ && next_ < count_ && !stopping()) spawn(next_++);
  finished = running_.empty() && next_ >= count_;
  return ended;
}

}  // namespace formsim
