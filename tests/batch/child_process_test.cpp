// The child-process primitive under ProcessPool (--isolate) and readInChild: the payload comes
// back whole, every way a child ends is told apart (exit code, signal, time limit), the memory
// limit holds in the child, and no child outlives its object, not even as a zombie.
#include "io/child_process.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>

namespace formsim {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Watches the child until it ended, as the pool and the reader do.
const ChildExit& finish(ChildProcess& child) {
  while (!child.update()) ChildProcess::waitForOutput({&child}, std::chrono::seconds(1));
  return child.result();
}

TEST(ChildProcess, PayloadComesBackWholeWithTheExitCode) {
  // 1 MiB of every byte value: far more than a pipe holds, so the parent must read while the
  // child still writes.
  std::string bytes(std::size_t{1} << 20, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<char>((i * 2654435761u) >> 13);
  ChildProcess child({}, [&](PayloadWriter& out) { return out.write(bytes) ? 5 : 6; });
  const ChildExit& end = finish(child);
  EXPECT_EQ(end.exit_code, 5);
  EXPECT_EQ(end.signal, 0);
  EXPECT_FALSE(end.timed_out);
  EXPECT_TRUE(child.payload() == bytes) << child.payload().size() << " bytes";
}

TEST(ChildProcess, AnAbortIsReportedAsItsSignalWithTheLastStderrLine) {
  ChildOptions o;
  o.stderr_to = ChildStream::capture;
  ChildProcess child(o, [](PayloadWriter& out) -> int {
    out.write("partial");
    std::fputs("first line\n", stderr);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // a second read of stderr
    std::fputs("b2_world.cpp:12: assertion failed\n", stderr);
    std::abort();
  });
  const ChildExit& end = finish(child);
  EXPECT_EQ(end.signal, SIGABRT);
  EXPECT_EQ(end.exit_code, -1);
  EXPECT_FALSE(end.timed_out);
  EXPECT_EQ(child.payload(), "partial");
  EXPECT_EQ(child.stderrTail(), "b2_world.cpp:12: assertion failed");
}

TEST(ChildProcess, AThrowEndsTheChildWithExitCodeOneAndItsText) {
  ChildOptions o;
  o.stderr_to = ChildStream::capture;
  ChildProcess child(o, [](PayloadWriter&) -> int { throw std::runtime_error("disk full"); });
  const ChildExit& end = finish(child);
  EXPECT_EQ(end.exit_code, 1);
  EXPECT_EQ(end.signal, 0);
  EXPECT_EQ(child.stderrTail(), "disk full");
}

TEST(ChildProcess, AChildPastItsTimeLimitIsKilled) {
  ChildOptions o;
  o.time_limit = 0.3;
  const Clock::time_point t0 = Clock::now();
  ChildProcess child(o, [](PayloadWriter&) {
    std::this_thread::sleep_for(std::chrono::seconds(30));
    return 0;
  });
  const ChildExit& end = finish(child);
  EXPECT_TRUE(end.timed_out);
  EXPECT_EQ(end.signal, SIGKILL);
  EXPECT_EQ(end.exit_code, -1);
  EXPECT_GE(end.seconds, 0.3);
  EXPECT_LT(since(t0), 10.0);
}

TEST(ChildProcess, ARestartedTimeLimitCountsFromTheRestart) {
  ChildOptions o;
  o.time_limit = 1.0;
  ChildProcess child(o, [](PayloadWriter& out) {
    out.write("B");
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    return 0;
  });
  // As readInChild does when the child begins the next file.
  bool restarted = false;
  while (!child.update()) {
    if (!restarted && !child.payload().empty()) {
      child.restartTimeLimit(60.0);
      restarted = true;
    }
    ChildProcess::waitForOutput({&child}, std::chrono::seconds(1));
  }
  EXPECT_TRUE(restarted);
  EXPECT_FALSE(child.result().timed_out);
  EXPECT_EQ(child.result().exit_code, 0);
}

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
// (An address limit cannot be tested under the sanitizers: they reserve terabytes of shadow.)
TEST(ChildProcess, TheMemoryLimitHoldsInTheChild) {
  const auto allocate = [](std::size_t bytes) {
    return [bytes](PayloadWriter&) {
      try {
        std::vector<char> big(bytes, 1);
        return big[bytes / 2] == 1 ? 0 : 8;
      } catch (const std::bad_alloc&) {
        return 7;
      }
    };
  };
  ChildOptions o;
  o.memory_limit_mb = 1024;
  ChildProcess over(o, allocate(std::size_t{4} << 30));
  EXPECT_EQ(finish(over).exit_code, 7);
  ChildProcess under(o, allocate(std::size_t{64} << 20));
  EXPECT_EQ(finish(under).exit_code, 0);
}
#endif

TEST(ChildProcess, SigintIsIgnoredOnlyWhenAsked) {
  const auto interrupted = [](PayloadWriter&) {
    ::raise(SIGINT);
    return 0;
  };
  ChildOptions o;
  ChildProcess dies(o, interrupted);
  EXPECT_EQ(finish(dies).signal, SIGINT);
  o.ignore_sigint = true;
  ChildProcess lives(o, interrupted);
  EXPECT_EQ(finish(lives).exit_code, 0);
}

TEST(ChildProcess, AChildStillRunningIsKilledAndReapedWithItsObject) {
  pid_t pid = -1;
  const Clock::time_point t0 = Clock::now();
  {
    ChildProcess child({}, [](PayloadWriter&) {
      std::this_thread::sleep_for(std::chrono::seconds(30));
      return 0;
    });
    pid = child.pid();
    EXPECT_FALSE(child.update());
  }
  EXPECT_LT(since(t0), 10.0);
  // Reaped: no longer our child (a zombie would still be waitable) and gone.
  errno = 0;
  EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
  errno = 0;
  EXPECT_EQ(::kill(pid, 0), -1);
  EXPECT_EQ(errno, ESRCH);
}

TEST(ChildProcess, WaitsForSeveralChildrenAtOnce) {
  std::vector<std::unique_ptr<ChildProcess>> children;
  for (int i = 0; i < 3; ++i)
    children.push_back(std::make_unique<ChildProcess>(ChildOptions{}, [i](PayloadWriter& out) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50 * (3 - i)));
      out.write(std::to_string(i));
      return i;
    }));
  std::vector<ChildProcess*> running;
  for (auto& c : children) running.push_back(c.get());
  std::string order;
  while (!running.empty()) {
    ChildProcess::waitForOutput(running, std::chrono::seconds(1));
    for (auto it = running.begin(); it != running.end();) {
      if (!(*it)->update()) {
        ++it;
        continue;
      }
      order += (*it)->payload();
      EXPECT_EQ((*it)->result().exit_code, std::stoi((*it)->payload()));
      it = running.erase(it);
    }
  }
  EXPECT_EQ(order.size(), 3u);
  EXPECT_NE(order.find('0'), std::string::npos);
  EXPECT_NE(order.find('1'), std::string::npos);
  EXPECT_NE(order.find('2'), std::string::npos);
}

}  // namespace
}  // namespace formsim
