// SIGINT, SIGTERM and SIGHUP for the whole process (docs/guide.md, "Interrupting formsim"). Until a
// command starts writing, a signal ends formsim at once with 128 + the signal (130 for Ctrl-C,
// 143 for SIGTERM, 129 for SIGHUP): loading, validating and expanding write nothing, so there is
// nothing to finish, and a parser or an expansion that runs for minutes cannot ignore it. While a
// DeferInterrupts lives (a file is being written, or a sweep that stops cooperatively runs) the
// signal is only recorded; the command finishes what it writes and then exits with that code.
#pragma once

#include <atomic>

namespace formsim::cli {

/// Installs the handlers; called once by main before any command runs.
void installInterruptHandlers();

/// The signal received so far (SIGINT, SIGTERM or SIGHUP), or 0.
int interruptSignal();

/// True once a signal was received: what a cooperative phase polls (e.g. SweepOptions::stop).
const std::atomic<bool>& interruptFlag();

/// `code`, or 128 + the signal when one was received: the exit code of a command that finished
/// its writes after a deferred signal.
int exitCodeAfterInterrupt(int code);

/// While alive, a signal is recorded instead of ending the process. Nests.
class DeferInterrupts {
 public:
  DeferInterrupts();
  ~DeferInterrupts();
  DeferInterrupts(const DeferInterrupts&) = delete;
  DeferInterrupts& operator=(const DeferInterrupts&) = delete;
};

}  // namespace formsim::cli
