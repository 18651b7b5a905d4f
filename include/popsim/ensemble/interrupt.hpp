// Ctrl-C during a long ensemble: while an InterruptGuard lives, SIGINT only raises a flag that
// the simulations poll (SimulationOptions::stop); a replicate that stopped throws Interrupted,
// which cancels the remaining tasks, and the command exits with status 130 writing nothing.
#pragma once

#include <atomic>
#include <stdexcept>

namespace popsim {

class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

// The flag SIGINT raises while a guard is installed.
const std::atomic<bool>& interrupt_flag();

class InterruptGuard {
 public:
  InterruptGuard();   // clears the flag and installs the handler
  ~InterruptGuard();  // restores the previous handler
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_)(int);
};

}  // namespace popsim
