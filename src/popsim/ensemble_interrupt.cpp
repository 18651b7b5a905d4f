#include <csignal>

#include "popsim/ensemble/interrupt.hpp"

namespace popsim {
namespace {

std::atomic<bool> interrupt_requested{false};

extern "C" void raise_interrupt_flag(int /*signal*/) {
  interrupt_requested.store(true);
}

}  // namespace

const std::atomic<bool>& interrupt_flag() {
  return interrupt_requested;
}

InterruptGuard::InterruptGuard() {
  interrupt_requested.store(false);
  previous_ = std::signal(SIGINT, raise_interrupt_flag);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_);
}

}  // namespace popsim
