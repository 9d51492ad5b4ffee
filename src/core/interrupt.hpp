// SIGINT and SIGTERM as a request to stop at the end of the current step: the long loops poll
// interrupt_signal() and, when it is set, write a checkpoint and leave through Interrupted. The one
// flag is process-wide state by nature (a signal reaches the process, not an object); nothing else
// in the program is global.
#pragma once
#include <stdexcept>
#include <string>

namespace cdem {

// Installs the handlers for SIGINT and SIGTERM. A second signal of either kind ends the process at
// once (the default action), for a user who does not want to wait for the checkpoint.
void install_interrupt_handlers();

// The signal received (SIGINT or SIGTERM), or 0.
int interrupt_signal();

// For tests: as if `signal` had been received (0 clears it).
void request_interrupt(int signal);

// Thrown once the work of an interrupted command is saved; main() exits with 128 + signal.
struct Interrupted : std::runtime_error {
  Interrupted(int sig, const std::string& what) : std::runtime_error(what), signal(sig) {}
  int signal;
};

}  // namespace cdem
