/// \file interrupt.cpp
/// The SIGINT handler of the `dynopt` tool (see commands.hpp).
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstring>

#include "app/commands.hpp"
#include "engine/solver/ipopt_solver.hpp"

namespace {

extern "C" void onInterrupt(int) {
  if (dynopt::stopRequested().exchange(true)) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
    return;
  }
  static const char msg[] =
      "\ndynopt: interrupted: stopping after the current iteration (Ctrl-C again aborts)\n";
  const ssize_t ignored = ::write(2, msg, sizeof msg - 1);
  (void)ignored;
}

}  // namespace

namespace dynopt::app {

void installInterruptHandler() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
}

}  // namespace dynopt::app
