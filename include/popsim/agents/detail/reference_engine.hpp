// The per-agent reference simulator, written the way a user would write it: every agent an
// object; one binary heap holds, for each agent, either its next revision time (in the game) or
// the end of its transit. Every revision is simulated, null ones included: draw the agent's
// switch probabilities from the full protocol matrix, switch or stay, draw its next clock.
// When lambda changes, every in-game agent's clock is redrawn (exact by memorylessness); the
// old heap entries are recognised as stale by an epoch number and skipped.
#pragma once

#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

#include "popsim/agents/detail/event.hpp"
#include "popsim/analysis/rate_control.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/block_protocols.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

class ReferenceEngine {
 public:
  // `lambda`: each population's rate.
  ReferenceEngine(const Problem& problem, const CountVector& initial,
                  const std::vector<double>& lambda, Engine& rng);

  // Processes the next pending entry (a revision or an arrival) if it is due at or before
  // `limit`; otherwise moves the clock to `limit` and returns kNone.
  AgentEvent advance(Time limit);
  ReferenceEngine(const Problem& problem, const CountVector& initial, double lambda, Engine& rng)
      : ReferenceEngine(problem, initial, std::vector<double>(problem.populations.size(), lambda),
                        rng) {}
  // The populations whose rate changed redraw their clocks (exact by memorylessness).
  void set_rates(const RateControl& rates);
  // Every population at rate `lambda`; every agent in the game redraws its clock.
  void set_lambda(double lambda);
  void resync() {}  // nothing is kept incrementally
  // Agents on the move from -> to at t = 0, arriving at these times (before the first event).
  void start_in_transit(Index from, Index to, const std::vector<double>& arrivals);

  Time time() const { return t_; }
  double lambda(int population = 0) const { return lambda_[static_cast<std::size_t>(population)]; }
  Count population() const { return static_cast<Count>(agents_.size()); }
  const CountVector& counts() const { return counts_; }
  Count in_transit() const { return in_transit_; }
  void in_transit_to(CountVector& out) const;
  bool conserved() const { return counts_.sum() + in_transit_ == population(); }

 private:
  struct Agent {
    std::int32_t strategy;  // while in transit: the strategy it will join
    std::uint32_t epoch;    // of its current revision clock
    bool in_transit;
  };
  struct Pending {
    Time time;
    std::uint32_t agent;
    std::uint32_t epoch;  // kArrival for the end of a transit
    bool operator>(const Pending& other) const {
      return time > other.time || (time == other.time && agent > other.agent);
    }
  };
  static constexpr std::uint32_t kArrival = 0xffffffffu;

  void schedule_revision(std::uint32_t agent);
  int population_of(std::uint32_t agent) const {
    return layout_.population_of(agents_[agent].strategy);
  }
  AgentEvent revise(std::uint32_t agent);
  void arrive(std::uint32_t agent);

  Game game_;      // on the flat state of all populations
  Delays delays_;  // likewise
  Layout layout_;
  BlockProtocols protocols_;
  Engine* rng_;
  std::vector<Agent> agents_;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> heap_;
  CountVector counts_;
  Count in_transit_ = 0;
  Vector x_, p_;
  Matrix switch_probabilities_;
  std::vector<double> lambda_;
  std::vector<std::uint32_t> epoch_;  // per population
  Time t_ = 0.0;
};

}  // namespace popsim
