// A stop request from outside (SIGINT, SIGTERM): long loops poll it every few thousand events
// and throw Interrupted, so a run ends cleanly with its finished work kept and exit status 130.
// This is the one piece of process-wide state in popsim: a signal handler has nowhere else to
// put it.
#pragma once

#include <stdexcept>

namespace popsim {

class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

bool stop_requested() noexcept;
void request_stop() noexcept;  // async-signal-safe
void clear_stop_request() noexcept;

// Throws Interrupted when a stop was requested.
inline void throw_if_stop_requested() {
  if (stop_requested()) throw Interrupted();
}

}  // namespace popsim
