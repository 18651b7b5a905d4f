#include "popsim/core/interrupt.hpp"

#include <atomic>

namespace popsim {
namespace {

std::atomic<bool> stop_flag{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

}  // namespace

bool stop_requested() noexcept {
  return stop_flag.load(std::memory_order_relaxed);
}
void request_stop() noexcept {
  stop_flag.store(true, std::memory_order_relaxed);
}
void clear_stop_request() noexcept {
  stop_flag.store(false, std::memory_order_relaxed);
}

}  // namespace popsim
