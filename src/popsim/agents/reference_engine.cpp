#include "popsim/agents/detail/reference_engine.hpp"

#include <limits>

#include "popsim/agents/detail/driver.hpp"
#include "popsim/agents/detail/initial_transit.hpp"
#include "popsim/agents/detail/run_setup.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/core/error.hpp"

namespace popsim {

namespace {

BlockProtocols protocols_of(const Problem& problem) {
  std::vector<Protocol> protocols;
  for (const Population& population : problem.populations) protocols.push_back(population.protocol);
  return BlockProtocols(problem.layout(), std::move(protocols));
}

}  // namespace

ReferenceEngine::ReferenceEngine(const Problem& problem, const CountVector& initial,
                                 const std::vector<double>& lambda, Engine& rng)
    : game_(flat_game(problem)),
      delays_(flat_delays(problem)),
      layout_(problem.layout()),
      protocols_(protocols_of(problem)),
      rng_(&rng),
      counts_(initial),
      x_(initial.size()),
      p_(initial.size()),
      lambda_(lambda),
      epoch_(lambda.size(), 0) {
  const Count population = initial.sum();
  if (population >= static_cast<Count>(std::numeric_limits<std::uint32_t>::max()))
    throw InputError(InputLocation{"", 0, "agents.N"},
                     "the per-agent reference simulator handles fewer than 2^32 agents");
  agents_.reserve(static_cast<std::size_t>(population));
  for (Index i = 0; i < initial.size(); ++i)
    for (Count k = 0; k < initial[i]; ++k)
      agents_.push_back({static_cast<std::int32_t>(i), 0, false});
  for (std::uint32_t a = 0; a < agents_.size(); ++a) schedule_revision(a);
}

void ReferenceEngine::schedule_revision(std::uint32_t agent) {
  const auto q = static_cast<std::size_t>(population_of(agent));
  agents_[agent].epoch = epoch_[q];
  if (lambda_[q] > 0.0) heap_.push({t_ + exponential1(*rng_) / lambda_[q], agent, epoch_[q]});
}

AgentEvent ReferenceEngine::advance(Time limit) {
  for (;;) {
    if (heap_.empty() || heap_.top().time > limit) {
      if (limit < std::numeric_limits<double>::infinity()) t_ = limit;
      return AgentEvent::kNone;
    }
    const Pending next = heap_.top();
    heap_.pop();
    if (next.epoch != kArrival && next.epoch != agents_[next.agent].epoch) continue;  // stale
    t_ = next.time;
    if (next.epoch == kArrival) {
      arrive(next.agent);
      return AgentEvent::kArrival;
    }
    return revise(next.agent);
  }
}

AgentEvent ReferenceEngine::revise(std::uint32_t agent) {
  Agent& a = agents_[agent];
  const Index from = a.strategy;
  const double population = static_cast<double>(agents_.size());
  for (Index k = 0; k < x_.size(); ++k) x_[k] = static_cast<double>(counts_[k]) / population;
  game_.payoff(x_, p_);
  if (layout_.populations() == 1)
    protocols_.protocol(0).switch_probabilities(x_, p_, switch_probabilities_);
  else
    protocols_.switch_probabilities(x_, p_, switch_probabilities_);
  double u = uniform01(*rng_);
  Index to = -1;
  for (Index j = 0; j < x_.size() && to < 0; ++j) {
    if (u < switch_probabilities_(from, j)) to = j;
    u -= switch_probabilities_(from, j);
  }
  // A forbidden move has probability 0: the agent stays (no renormalisation of the others).
  if (to < 0 || !delays_.allowed(from, to)) {
    schedule_revision(agent);
    return AgentEvent::kNullRevision;
  }
  --counts_[from];
  a.strategy = static_cast<std::int32_t>(to);
  // Each agent draws its own transit time (a fixed law draws nothing: d_ji).
  const double delay = delays_.law_of(from, to).sample(delays_.d(from, to), *rng_);
  if (delay > 0.0) {
    a.in_transit = true;
    ++in_transit_;
    heap_.push({t_ + delay, agent, kArrival});
  } else {
    ++counts_[to];
    schedule_revision(agent);
  }
  return AgentEvent::kSwitch;
}

void ReferenceEngine::arrive(std::uint32_t agent) {
  Agent& a = agents_[agent];
  a.in_transit = false;
  --in_transit_;
  ++counts_[a.strategy];
  schedule_revision(agent);
}

void ReferenceEngine::set_lambda(double lambda) {
  for (std::size_t q = 0; q < lambda_.size(); ++q) {
    lambda_[q] = lambda;
    ++epoch_[q];
  }
  for (std::uint32_t a = 0; a < agents_.size(); ++a)
    if (!agents_[a].in_transit) schedule_revision(a);
}

void ReferenceEngine::set_rates(const RateControl& rates) {
  std::vector<char> changed(lambda_.size(), 0);
  for (std::size_t q = 0; q < lambda_.size(); ++q) {
    const double lambda = rates.lambda(static_cast<int>(q));
    changed[q] = lambda != lambda_[q] || lambda_.size() == 1;
    lambda_[q] = lambda;
    epoch_[q] += changed[q] ? 1 : 0;
  }
  for (std::uint32_t a = 0; a < agents_.size(); ++a)
    if (!agents_[a].in_transit && changed[static_cast<std::size_t>(population_of(a))])
      schedule_revision(a);
}

void ReferenceEngine::in_transit_to(CountVector& out) const {
  out.setZero(counts_.size());
  for (const Agent& a : agents_)
    if (a.in_transit) ++out[a.strategy];
}

void ReferenceEngine::start_in_transit(Index /*from*/, Index to,
                                       const std::vector<double>& arrivals) {
  if (agents_.size() + arrivals.size() >= std::numeric_limits<std::uint32_t>::max())
    throw InputError(InputLocation{"", 0, "agents.N"},
                     "the per-agent reference simulator handles fewer than 2^32 agents");
  for (double t : arrivals) {
    const auto agent = static_cast<std::uint32_t>(agents_.size());
    agents_.push_back({static_cast<std::int32_t>(to), 0, true});
    heap_.push({t, agent, kArrival});
    ++in_transit_;
  }
}

SimulationResult simulate_reference(const Problem& problem, const AgentSpec& agents, Engine& engine,
                                    const SimulationOptions& options) {
  agents_detail::RunSetup run = agents_detail::set_up_run(problem, agents, AgentMethod::kExact);
  ReferenceEngine simulator(problem, run.initial, agents_detail::initial_lambdas(run.rates),
                            engine);
  agents_detail::start_in_transit(simulator, flat_delays(problem), run.in_transit,
                                  flat_initial_arrival(problem), engine);
  return run_on_grid(simulator, problem, agents, run.rates, options);
}

}  // namespace popsim
