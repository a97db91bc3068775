#include "sph/run/interrupt.h"

#include <csignal>

namespace sph::run {

namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) { g_signal = sig; }
}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

int pending_interrupt() { return static_cast<int>(g_signal); }

void clear_interrupt() { g_signal = 0; }

}  // namespace sph::run
