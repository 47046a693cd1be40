#include "batch/process_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace formsim {

namespace {

using Clock = std::chrono::steady_clock;

void writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// Reads what is there without blocking; false at end of file.
bool drain(int fd, std::string& into) {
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

std::string lastLine(const std::string& text) {
  std::size_t end = text.find_last_not_of("\n");
  if (end == std::string::npos) return "";
  const std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

}  // namespace

struct ProcessPool::Child {
  std::size_t k = 0;
  pid_t pid = -1;
  int out = -1, err = -1;  // read ends: the job's payload, the child's stderr
  bool out_open = true, err_open = true;
  Clock::time_point started;
  ChildEnd end;
};

ProcessPool::ProcessPool(std::size_t processes, std::size_t count, ProcessLimits limits,
                         const std::atomic<bool>* stop)
    : count_(count), limits_(limits), stop_(stop) {
  if (processes == 0) processes = std::max(1u, std::thread::hardware_concurrency());
  processes_ = processes;
}

ProcessPool::~ProcessPool() { killAll(); }

void ProcessPool::spawn(std::size_t k) {
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  }
  std::fflush(nullptr);  // nothing buffered in the parent may be written twice
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork: " + std::string(strerror(errno)));
  if (pid == 0) {
    // The child: default signals (a Ctrl-C reaches the whole process group; the parent
    // decides), its stderr into the pipe, the memory limit, the job, and _exit without
    // running the parent's atexit handlers or flushing its copies of stdio buffers.
    ::signal(SIGINT, SIG_IGN);
    ::signal(SIGTERM, SIG_DFL);
    ::dup2(err[1], 2);
    ::close(out[0]);
    ::close(err[0]);
    if (limits_.memory_limit_mb > 0) {
      const rlim_t bytes = static_cast<rlim_t>(limits_.memory_limit_mb) * 1024 * 1024;
      const struct rlimit rl { bytes, bytes };
      ::setrlimit(RLIMIT_AS, &rl);
    }
    const std::string payload = job_(k);
    writeAll(out[1], payload);
    ::close(out[1]);
    ::_exit(0);
  }
  ::close(out[1]);
  ::close(err[1]);
  ::fcntl(out[0], F_SETFL, O_NONBLOCK);
  ::fcntl(err[0], F_SETFL, O_NONBLOCK);
  auto* c = new Child;
  c->k = k;
  c->pid = pid;
  c->out = out[0];
  c->err = err[0];
  c->started = Clock::now();
  running_.push_back(c);
}

void ProcessPool::killAll() {
  for (Child* c : running_) {
    ::kill(c->pid, SIGKILL);
    ::waitpid(c->pid, nullptr, 0);
    ::close(c->out);
    ::close(c->err);
    delete c;
  }
  running_.clear();
}

std::vector<std::pair<std::size_t, ChildEnd>> ProcessPool::collect(
    std::chrono::milliseconds timeout, bool& finished) {
  std::vector<std::pair<std::size_t, ChildEnd>> ended;
  finished = false;
  if (stopping()) {
    killAll();
    finished = true;
    return ended;
  }
  while (running_.size() < processes_ && next_ < count_) spawn(next_++);
  if (running_.empty()) {
    finished = true;
    return ended;
  }
  std::vector<pollfd> fds;
  for (Child* c : running_) {
    if (c->out_open) fds.push_back({c->out, POLLIN, 0});
    if (c->err_open) fds.push_back({c->err, POLLIN, 0});
  }
  // Short polls so that a time limit and a stop are noticed within 50 ms.
  const int wait_ms = static_cast<int>(std::min<long>(timeout.count(), 50));
  if (!fds.empty()) ::poll(fds.data(), fds.size(), wait_ms);
  const Clock::time_point now = Clock::now();
  for (auto it = running_.begin(); it != running_.end();) {
    Child& c = **it;
    if (c.out_open) c.out_open = drain(c.out, c.end.payload);
    if (c.err_open) {
      std::string text;
      c.err_open = drain(c.err, text);
      // Keep only the tail: a chatty child must not fill the parent's memory.
      c.end.stderr_tail = lastLine(c.end.stderr_tail + text);
    }
    const double seconds = std::chrono::duration<double>(now - c.started).count();
    if (limits_.time_limit > 0.0 && seconds > limits_.time_limit && !c.end.timed_out) {
      c.end.timed_out = true;
      ::kill(c.pid, SIGKILL);
    }
    int status = 0;
    const pid_t r = (c.out_open || c.err_open) && !c.end.timed_out
                        ? ::waitpid(c.pid, &status, WNOHANG)
                        : ::waitpid(c.pid, &status, 0);
    if (r != c.pid) {
      ++it;
      continue;
    }
    // Whatever is left in the pipes after the end.
    if (c.out_open) drain(c.out, c.end.payload);
    if (c.err_open) {
      std::string text;
      drain(c.err, text);
      c.end.stderr_tail = lastLine(c.end.stderr_tail + text);
    }
    c.end.seconds = seconds;
    if (WIFEXITED(status)) c.end.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) c.end.signal = WTERMSIG(status);
    ::close(c.out);
    ::close(c.err);
    ended.emplace_back(c.k, std::move(c.end));
    delete *it;
    it = running_.erase(it);
  }
  // Refill the freed slots now: the caller journals the ended runs (an fdatasync each) before
  // it calls again, and the children need not wait for that.
  while (running_.size() < processes_ && next_ < count_ && !stopping()) spawn(next_++);
  finished = running_.empty() && next_ >= count_;
  return ended;
}

}  // namespace formsim
