#pragma once
// Python's own SIGINT and SIGTERM handlers, kept while a run installs porebox's (which
// stop it after the current step, with its outputs and a checkpoint while shearing),
// and put back when it returns.
#include <csignal>

namespace porebox {

struct SignalsKept {
  struct sigaction interrupt {}, terminate {};
  SignalsKept() {
    sigaction(SIGINT, nullptr, &interrupt);
    sigaction(SIGTERM, nullptr, &terminate);
  }
  ~SignalsKept() {
    sigaction(SIGINT, &interrupt, nullptr);
    sigaction(SIGTERM, &terminate, nullptr);
  }
  SignalsKept(const SignalsKept&) = delete;
  SignalsKept& operator=(const SignalsKept&) = delete;
};

}  // namespace porebox
