// Holds SIGINT, SIGTERM and SIGHUP back from the calling thread while a file is made and put in
// place, so that a signal cannot end formsim between creating a file and renaming or removing
// it (a temporary or a probe left in the user's folder). A signal that came meanwhile is
// delivered when the hold ends: to the command's handler (cli/interrupt.hpp), which then ends
// formsim or lets it finish, as it decides.
#pragma once

#include <signal.h>

namespace formsim {

class HeldSignals {
 public:
  HeldSignals() {
    sigset_t held;
    sigemptyset(&held);
    sigaddset(&held, SIGINT);
    sigaddset(&held, SIGTERM);
    sigaddset(&held, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &held, &before_);
  }
  ~HeldSignals() { pthread_sigmask(SIG_SETMASK, &before_, nullptr); }
  HeldSignals(const HeldSignals&) = delete;
  HeldSignals& operator=(const HeldSignals&) = delete;

 private:
  sigset_t before_;
};

}  // namespace formsim
