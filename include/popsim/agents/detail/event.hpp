// What one step of an agent simulator did.
#pragma once

namespace popsim {

enum class AgentEvent {
  kNone,          // nothing happened up to the time limit; the clock now stands there
  kSwitch,        // an agent left its strategy (into transit, or straight to the new one)
  kArrival,       // an agent in transit joined its new strategy
  kNullRevision,  // a revision without a switch (the reference simulator; a forbidden move)
};

// Switches and arrivals are the events reported in summary.json; null revisions are not.
inline bool counts_as_event(AgentEvent event) {
  return event == AgentEvent::kSwitch || event == AgentEvent::kArrival;
}

}  // namespace popsim
