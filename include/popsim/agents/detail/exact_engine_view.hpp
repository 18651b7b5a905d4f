// A running exact engine behind a virtual interface, for callers that step it event by event
// and do not need its compile-time type: tests and diagnostics. Every distinct callable handed
// to with_exact_engine instantiates the engine for each game, protocol, strategy count and
// transit store (about a minute of compilation per caller under the sanitizers); callers of
// visit_exact_engine share the one instantiation compiled into the library. The virtual call
// per event costs nothing next to an event; the hot paths (simulate_exact, the benchmarks) keep
// the templates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "popsim/agents/detail/event.hpp"
#include "popsim/analysis/rate_control.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

// The members of ExactEngine that stepping, the grid driver (run_on_grid) and the tests use;
// each forwards to the engine's member of the same name.
class ExactEngineView {
 public:
  virtual ~ExactEngineView() = default;
  virtual AgentEvent advance(Time limit) = 0;
  virtual void set_lambda(double lambda) = 0;
  virtual void set_rates(const RateControl& rates) = 0;
  virtual void resync() = 0;
  virtual Time time() const = 0;
  virtual Count population() const = 0;
  // The engine's own counts, not a copy (the grid driver reads them once per strategy).
  virtual Eigen::Ref<const CountVector> counts() const = 0;
  virtual Count in_transit() const = 0;
  virtual void in_transit_to(CountVector& out) const = 0;
  virtual std::uint64_t switches() const = 0;
  virtual std::uint64_t arrivals() const = 0;
  virtual Index last_from() const = 0;
  virtual Index last_to() const = 0;
  virtual std::uint64_t transit_bytes() const = 0;
  virtual bool conserved() const = 0;
};

// with_exact_engine(problem, initial, lambda, rng, f) with f(ExactEngineView&).
void visit_exact_engine(const Problem& problem, const CountVector& initial,
                        const std::vector<double>& lambda, Engine& rng,
                        const std::function<void(ExactEngineView&)>& f);

inline void visit_exact_engine(const Problem& problem, const CountVector& initial, double lambda,
                               Engine& rng, const std::function<void(ExactEngineView&)>& f) {
  visit_exact_engine(problem, initial, std::vector<double>{lambda}, rng, f);
}

}  // namespace popsim
