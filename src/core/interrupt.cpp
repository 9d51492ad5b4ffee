#include "core/interrupt.hpp"

#include <csignal>

namespace cdem {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void on_signal(int sig) {
  received = sig;
  std::signal(sig == SIGINT ? SIGTERM : SIGINT, SIG_DFL);  // the other one ends the process at once too
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the same signal again: the default action, at once
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interrupt_signal() { return received; }

void request_interrupt(int signal) { received = signal; }

}  // namespace cdem
