#pragma once
// SIGINT and SIGTERM end a run cleanly: the handler only records the signal; every
// step loop asks `check_interrupt` after its step, which throws Interrupted, and the
// run writes what it has (series.csv is already flushed, summary.json says
// "interrupted") and exits 128 + signal (130, 143).
#include <stdexcept>
#include <string>

namespace porebox {

class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

void install_interrupt_handlers();
int pending_signal();  // 0 if none
// Records `signal` as if it had arrived: the run stops after its current step, as on
// Ctrl-C (the live Simulation's close()).
void request_interrupt(int signal);
// Throws Interrupted (naming the stage, step and time) when a signal has arrived.
void check_interrupt(const char* stage, long long step, double time);

}  // namespace porebox
