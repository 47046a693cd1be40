#include "cli/interrupt.hpp"

#include <signal.h>
#include <unistd.h>

namespace formsim::cli {

namespace {

// Lock-free atomics are async-signal-safe; the handler touches nothing else but write(2) and
// _exit(2).
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
std::atomic<int> g_defer{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free);

void say(const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  const ssize_t ignored = ::write(2, text, n);
  (void)ignored;  // nothing to do about a closed stderr while exiting
}

extern "C" void onInterrupt(int sig) {
  int expected = 0;
  g_signal.compare_exchange_strong(expected, sig);
  g_stop = true;
  if (g_defer.load() > 0) return;
  // Nothing is being written: stop now. _exit skips atexit handlers and stdio buffers, which
  // hold nothing that must reach a file at this point.
  say(sig == SIGTERM  ? "formsim: terminated (SIGTERM)\n"
      : sig == SIGHUP ? "formsim: hung up (SIGHUP)\n"
                      : "formsim: interrupted (SIGINT)\n");
  ::_exit(128 + sig);
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  // A closed terminal or an ssh session that drops: stop as cleanly as on SIGTERM.
  sigaction(SIGHUP, &sa, nullptr);
}

int interruptSignal() { return g_signal.load(); }

const std::atomic<bool>& interruptFlag() { return g_stop; }

int exitCodeAfterInterrupt(int code) {
  const int sig = g_signal.load();
  return sig != 0 ? 128 + sig : code;
}

DeferInterrupts::DeferInterrupts() { ++g_defer; }

DeferInterrupts::~DeferInterrupts() { --g_defer; }

}  // namespace formsim::cli
