// SIGINT and SIGTERM in the long commands (train, sweep): inside their
// work phase (the epochs, the runs), where stopping must save state or
// leave nothing half-done, a signal sets a flag the work reads between
// steps; outside it (set-up: maps, networks, truncation bounds, fields;
// the final outputs), nothing can be half-done, so the process ends at
// once with exit status 128 + the signal and one line on stderr.
#pragma once

#include <atomic>

namespace rbfnav::app {

struct Interrupt {
  std::atomic<bool> stop{false};     ///< set by a signal in the work phase
  std::atomic<bool> in_work{false};  ///< the command's work phase (the engine sets it)
};

/// Installs the handlers (once per process) and returns the flags.
/// outside_message: the line printed when a signal ends the process outside
/// the work phase (a string literal: it must outlive the process).
Interrupt& install_interrupt(const char* outside_message);

}  // namespace rbfnav::app
