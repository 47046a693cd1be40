#include "io/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>

namespace formsim {

namespace {

ForkHooks fork_hooks;

bool writeAll(int fd, std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Reads what the pipe holds without blocking; false at end of file.
bool drainPipe(int fd, std::string& into) {
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) {
      into.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
  }
}

// Drops everything before the last non-empty line. Its newline stays, so that the next chunk
// read starts a line of its own instead of extending this one.
void keepLastLine(std::string& tail) {
  const std::size_t end = tail.find_last_not_of('\n');
  if (end == std::string::npos) {
    tail.clear();
    return;
  }
  const std::size_t begin = tail.rfind('\n', end);
  if (begin != std::string::npos) tail.erase(0, begin + 1);
}

// The child, after fork: never returns into the caller.
[[noreturn]] void runChild(const ChildOptions& options, int payload_fd, int stderr_fd,
                           const ChildProcess::Body& body) {
  // A Ctrl-C reaches the whole process group: the caller says whether the child dies with it
  // or leaves the decision to the parent. The parent's handlers are not for the copy.
  ::signal(SIGINT, options.ignore_sigint ? SIG_IGN : SIG_DFL);
  ::signal(SIGHUP, options.ignore_sigint ? SIG_IGN : SIG_DFL);  // a hang-up reaches the group too
  ::signal(SIGTERM, SIG_DFL);
  if (options.stdout_to == ChildStream::null || options.stderr_to == ChildStream::null) {
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (null >= 0) {
      if (options.stdout_to == ChildStream::null) ::dup2(null, STDOUT_FILENO);
      if (options.stderr_to == ChildStream::null) ::dup2(null, STDERR_FILENO);
    }
  }
  if (stderr_fd >= 0) ::dup2(stderr_fd, STDERR_FILENO);
  if (options.memory_limit_mb > 0) {
    const rlim_t bytes = static_cast<rlim_t>(options.memory_limit_mb) * 1024 * 1024;
    const struct rlimit rl { bytes, bytes };
    ::setrlimit(RLIMIT_AS, &rl);
  }
  int code = 1;
  try {
    PayloadWriter out(payload_fd);
    code = body(out);
  } catch (const std::exception& e) {
    writeAll(STDERR_FILENO, std::string(e.what()) + "\n");
  } catch (...) {
    writeAll(STDERR_FILENO, "unknown exception\n");
  }
  ::_exit(code);
}

}  // namespace

void setForkHooks(const ForkHooks& hooks) { fork_hooks = hooks; }

bool PayloadWriter::write(std::string_view bytes) { return writeAll(fd_, bytes); }

SpawnError::SpawnError(Step step, int error)
    : std::runtime_error(std::string(step == Step::pipe ? "pipe: " : "fork: ") +
                         std::strerror(error)),
      step_(step),
      error_(error) {}

ChildProcess::ChildProcess(const ChildOptions& options, const Body& body) {
  int payload[2];
  int err[2] = {-1, -1};
  if (::pipe2(payload, O_CLOEXEC) != 0) throw SpawnError(SpawnError::Step::pipe, errno);
  if (options.stderr_to == ChildStream::capture && ::pipe2(err, O_CLOEXEC) != 0) {
    const int error = errno;
    ::close(payload[0]);
    ::close(payload[1]);
    throw SpawnError(SpawnError::Step::pipe, error);
  }
  // Nothing buffered in the parent may be written a second time from the child's copy.
  std::fflush(nullptr);
  if (fork_hooks.before != nullptr) fork_hooks.before();
  const pid_t pid = ::fork();
  if (pid != 0 && fork_hooks.after_parent != nullptr) fork_hooks.after_parent();
  if (pid < 0) {
    const int error = errno;
    for (const int fd : {payload[0], payload[1], err[0], err[1]})
      if (fd >= 0) ::close(fd);
    throw SpawnError(SpawnError::Step::fork, error);
  }
  if (pid == 0) {
    if (fork_hooks.after_child != nullptr) fork_hooks.after_child();
    ::close(payload[0]);
    if (err[0] >= 0) ::close(err[0]);
    runChild(options, payload[1], err[1], body);
  }
  pid_ = pid;
  started_ = Clock::now();
  ::close(payload[1]);
  if (err[1] >= 0) ::close(err[1]);
  // Non-blocking, so that update() never waits for a child that has nothing to say.
  payload_fd_ = payload[0];
  stderr_fd_ = err[0];
  for (const int fd : {payload_fd_, stderr_fd_})
    if (fd >= 0) ::fcntl(fd, F_SETFL, O_NONBLOCK);
  restartTimeLimit(options.time_limit);
}

ChildProcess::~ChildProcess() {
  if (!ended_) {
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  closePipes();
}

void ChildProcess::restartTimeLimit(double seconds) {
  has_deadline_ = seconds > 0.0;
  // At most ~30 years: a longer limit is none, and the conversion below must not overflow.
  if (has_deadline_)
    deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(std::min(seconds, 1e9)));
}

void ChildProcess::waitForOutput(const std::vector<ChildProcess*>& children,
                                 std::chrono::milliseconds timeout) {
  const Clock::time_point now = Clock::now();
  Clock::time_point until = now + timeout;
  std::vector<pollfd> fds;
  for (const ChildProcess* c : children) {
    if (c->payload_fd_ >= 0) fds.push_back({c->payload_fd_, POLLIN, 0});
    if (c->stderr_fd_ >= 0) fds.push_back({c->stderr_fd_, POLLIN, 0});
    if (c->has_deadline_ && !c->ended_) until = std::min(until, c->deadline_);
  }
  if (fds.empty()) return;
  // Rounded up: waking a little before the deadline would only poll again.
  const auto wait = std::chrono::ceil<std::chrono::milliseconds>(until - now).count();
  ::poll(fds.data(), fds.size(), static_cast<int>(std::max<decltype(wait)>(wait, 0)));
}

void ChildProcess::drain() {
  if (payload_fd_ >= 0 && !drainPipe(payload_fd_, payload_)) {
    ::close(payload_fd_);
    payload_fd_ = -1;
  }
  if (stderr_fd_ >= 0) {
    const bool open = drainPipe(stderr_fd_, stderr_tail_);
    // Only the last line is kept: a chatty child must not fill the parent's memory.
    keepLastLine(stderr_tail_);
    if (!open) {
      ::close(stderr_fd_);
      stderr_fd_ = -1;
    }
  }
}

void ChildProcess::closePipes() {
  for (int* fd : {&payload_fd_, &stderr_fd_}) {
    if (*fd >= 0) ::close(*fd);
    *fd = -1;
  }
}

bool ChildProcess::update() {
  if (ended_) return true;
  drain();
  const Clock::time_point now = Clock::now();
  if (has_deadline_ && now >= deadline_ && !result_.timed_out) {
    result_.timed_out = true;
    ::kill(pid_, SIGKILL);
  }
  // While a pipe is open the child may still be running: look without waiting. A killed child,
  // or one whose pipes all reached end of file because it exited, ends at once.
  const int flags = pipesOpen() && !result_.timed_out ? WNOHANG : 0;
  int status = 0;
  pid_t r;
  do {
    r = ::waitpid(pid_, &status, flags);
  } while (r < 0 && errno == EINTR);
  if (r != pid_) return false;
  drain();  // what it wrote just before it ended
  closePipes();
  ended_ = true;
  result_.seconds = std::chrono::duration<double>(now - started_).count();
  if (WIFEXITED(status)) result_.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result_.signal = WTERMSIG(status);
  return true;
}

std::string ChildProcess::stderrTail() const {
  return stderr_tail_.substr(0, stderr_tail_.find_last_not_of('\n') + 1);
}

}  // namespace formsim
