#include "base/interrupt.h"

#include <csignal>
#include <sstream>

namespace porebox {

namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int s) { g_signal = s; }
}  // namespace

void install_interrupt_handlers() {
  g_signal = 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

int pending_signal() { return g_signal; }

void request_interrupt(int signal) { g_signal = signal; }

void check_interrupt(const char* stage, long long step, double time) {
  if (g_signal == 0) return;
  std::ostringstream s;
  s << "interrupted by " << (g_signal == SIGINT ? "SIGINT" : g_signal == SIGTERM ? "SIGTERM" : "a signal")
    << " in stage " << stage << " at step " << step << ", t = " << time << " s";
  throw Interrupted(g_signal, s.str());
}

}  // namespace porebox
