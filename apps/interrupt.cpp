#include "interrupt.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace rbfnav::app {

namespace {

Interrupt g_interrupt;
const char* g_outside_message = "";

extern "C" void on_interrupt(int sig) {
  if (!g_interrupt.in_work.load()) {
    // Only async-signal-safe calls here: write and _exit.
    [[maybe_unused]] const auto n = ::write(2, g_outside_message, std::strlen(g_outside_message));
    ::_exit(128 + sig);
  }
  g_interrupt.stop.store(true);
}

}  // namespace

Interrupt& install_interrupt(const char* outside_message) {
  g_outside_message = outside_message;
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  return g_interrupt;
}

}  // namespace rbfnav::app
