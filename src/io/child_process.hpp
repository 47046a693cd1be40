// One function run in a forked child process and watched from the parent: the bytes it sends
// back, the last line of its stderr, a wall-clock limit and how it ended. It is what code that
// may crash, abort or hang runs in when formsim must survive it: a sweep's runs under --isolate
// (batch/process_pool.hpp) and the first read of a file formsim did not write
// (io/sandboxed_read.hpp).
//
// fork copies only the calling thread: start a child only while the process has no other
// thread, or the child may inherit a lock another thread held.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace formsim {

/// Where one of the child's standard streams goes.
enum class ChildStream {
  inherit,  ///< the parent's (usually the terminal)
  null,     ///< /dev/null
  capture,  ///< stderr only: a pipe the parent reads, see ChildProcess::stderrTail
};

struct ChildOptions {
  ChildStream stdout_to = ChildStream::inherit;  ///< inherit or null
  ChildStream stderr_to = ChildStream::inherit;  ///< inherit, null or capture
  /// SIGINT and SIGHUP ignored in the child instead of their default action. SIGTERM always has its
  /// default action there: the parent's handlers are meant for the parent.
  bool ignore_sigint = false;
  std::uint64_t memory_limit_mb = 0;  ///< address space of the child (RLIMIT_AS), 0 = none
  double time_limit = 0.0;            ///< wall seconds from the start, 0 = none; then SIGKILL
};

/// How the child ended, as the parent saw it.
struct ChildExit {
  int exit_code = -1;      ///< exit status, -1 when a signal ended it
  int signal = 0;          ///< the signal that ended it, 0 when it exited
  bool timed_out = false;  ///< SIGKILLed by the parent after the time limit
  double seconds = 0.0;    ///< wall time from the start to the end, in seconds
};

/// The child's end of the payload pipe, handed to the body.
class PayloadWriter {
 public:
  explicit PayloadWriter(int fd) : fd_(fd) {}
  /// Writes all of `bytes`, blocking while the pipe is full; false when the parent no longer
  /// reads (it was killed or closed its end).
  bool write(std::string_view bytes);

 private:
  int fd_;
};

/// What must be told of every fork ChildProcess makes: an embedded Python interpreter must
/// hold its GIL across the fork and re-initialise its thread states in the child (what
/// os.fork does around fork()), or a child could start with the GIL held by a thread it does
/// not have. Each may be null. `after_child` runs in the child before the body.
struct ForkHooks {
  void (*before)() = nullptr;
  void (*after_parent)() = nullptr;
  void (*after_child)() = nullptr;
};
/// Replaces the hooks (none by default). Set them before a child is started, from the thread
/// that starts children.
void setForkHooks(const ForkHooks& hooks);

/// Thrown when the child cannot be started; what() is "pipe: <why>" or "fork: <why>".
class SpawnError : public std::runtime_error {
 public:
  enum class Step { pipe, fork };
  SpawnError(Step step, int error);
  Step step() const { return step_; }
  int error() const { return error_; }  ///< the errno of the failed call

 private:
  Step step_;
  int error_;
};

class ChildProcess {
 public:
  /// Runs in the child; returns its exit code. The child then ends with _exit, so that neither
  /// the parent's atexit handlers (HDF5's shutdown among them) nor its copies of stdio buffers
  /// run twice. A body that throws ends the child with exit code 1 and the exception's text as
  /// the last line of its stderr: unwinding into the caller's frames would run the parent's
  /// destructors (and the rest of its program) in the copy.
  using Body = std::function<int(PayloadWriter&)>;

  /// Forks the child and starts its clock. Throws SpawnError when it cannot.
  ChildProcess(const ChildOptions& options, const Body& body);
  /// Kills (SIGKILL) and reaps a child still running: none is left behind as a zombie.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Waits until one of `children` has output or an end to read, one's time limit passes, or
  /// `timeout` passed. Returns at once when none has a pipe left open.
  static void waitForOutput(const std::vector<ChildProcess*>& children,
                            std::chrono::milliseconds timeout);

  /// Without blocking, reads what the pipes hold, kills the child when its time limit passed,
  /// and reaps it when it ended; true once it ended. It blocks only for a child that ends at
  /// once: killed, or with every pipe at end of file.
  bool update();

  /// The time limit starts again: `seconds` from now (0 = none).
  void restartTimeLimit(double seconds);

  bool ended() const { return ended_; }
  const ChildExit& result() const { return result_; }  ///< complete once ended()
  pid_t pid() const { return pid_; }
  /// What the body wrote so far (all of it once ended()).
  const std::string& payload() const { return payload_; }
  std::string takePayload() { return std::move(payload_); }
  /// The last non-empty line the child wrote to a captured stderr, without its newline.
  std::string stderrTail() const;

 private:
  using Clock = std::chrono::steady_clock;
  void drain();
  bool pipesOpen() const { return payload_fd_ >= 0 || stderr_fd_ >= 0; }
  void closePipes();

  pid_t pid_ = -1;
  int payload_fd_ = -1;  // read ends, -1 once at end of file
  int stderr_fd_ = -1;
  Clock::time_point started_;
  Clock::time_point deadline_;
  bool has_deadline_ = false;
  bool ended_ = false;
  ChildExit result_;
  std::string payload_;
  std::string stderr_tail_;  // from the start of the last non-empty line
};

}  // namespace formsim
