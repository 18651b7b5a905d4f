// The tau-leap simulator's state and its one-step leap, templated on the game and protocol
// models (chosen once, by with_tau_leap_engine, with std::visit).
//
// A leap over [t, t + tau) freezes the payoffs, hence the switch probabilities rho_ji. With
// them frozen, an agent playing j leaves at its first switching revision, which comes at rate
// lambda r_j, r_j = sum_i rho_ji, and then goes to i with probability rho_ji / r_j. So each of
// the agents playing j during an exposure e leaves with probability 1 - exp(-lambda r_j e), to i
// with probability (1 - exp(-lambda r_j e)) rho_ji / r_j: the departures of a strategy are one
// multinomial of its count, drawn by conditional binomials (tau_leap_binomial.hpp), never more
// than there are agents. (This is the exact law of the step for frozen payoffs; the cruder
// "revise with probability 1 - exp(-lambda tau), then pick i with rho_ji" has the same
// first-order bias.) Departures on a pair with d_ji > 0 go into the transit buckets
// (tau_leap_buckets.hpp), which also give each step's arrivals; those with d_ji = 0 join i.
//
// Two schemes (TauLeapScheme):
// - first order: rho at the counts at t; the c_j agents present at t are exposed for tau;
//   arrivals and zero-delay joins of the step join at t + tau. Bias O(tau).
// - midpoint (the default): rho at a predicted midpoint x(t + tau / 2) = (c + a / 2) / N plus
//   an Euler half step of the departures (and zero-delay joins) at the rates at t, a the step's
//   arrivals from transit (spread over the step). Then the c_j agents present at t are exposed
//   for tau, and a second wave, the a_j arrivals plus the first wave's zero-delay joins, for
//   tau / 2 (on average they join mid-step); the second wave's zero-delay switches join at
//   t + tau. The expected departures are then lambda r_j(mid) tau x_j(mid) N + O(tau^3): bias
//   O(tau^2) (measured: tests/statistical/tau_leap_meanfield_test.cpp). Delays shorter than
//   tau are first order in either scheme (their share back within the step joins at t + tau).
// Every count is an integer and in-game plus in-transit agents equal N after every step
// (asserted in debug builds). Per step O(n^2) work and random draws, whatever N.
//
// The simulator interface of driver.hpp: advance(limit) runs one leap when the leap ends
// at or before `limit` (limits are whole multiples of tau, checked by check_tau_leap) and
// reports it as kSwitch; the driver's count of those is the number of leaps, the number of
// agents that departed and arrived is agent_events().
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "popsim/agents/detail/event.hpp"
#include "popsim/agents/detail/tau_leap_binomial.hpp"
#include "popsim/agents/detail/tau_leap_buckets.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/analysis/rate_control.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/block_protocols.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

template <class GameModel, class ProtocolModel>
class TauLeapEngine {
 public:
  // `lambda`: each population's rate; `layout`: where each population's strategies are.
  TauLeapEngine(GameModel game, ProtocolModel protocol, const Delays& delays, Layout layout,
                const CountVector& initial, const std::vector<double>& lambda, double tau,
                TauLeapScheme scheme, Engine& rng)
      : game_(std::move(game)),
        protocol_(std::move(protocol)),
        buckets_(delays, tau),
        rng_(&rng),
        counts_(initial),
        arriving_(initial.size()),
        rejoin_(initial.size()),
        joined_(initial.size()),
        moved_(initial.size()),
        n_(initial.size()),
        population_(initial.sum()),
        x_(initial.size()),
        p_(initial.size()),
        rho_(initial.size(), initial.size()),
        layout_(std::move(layout)),
        lambda_(lambda),
        tau_(tau),
        scheme_(scheme) {
    // The forbidden moves within a population (the protocols already give 0 across them).
    for (Index j = 0; j < n_; ++j)
      for (Index i = 0; i < n_; ++i)
        if (i != j && !delays.allowed(j, i) && layout_.population_of(j) == layout_.population_of(i))
          forbidden_.emplace_back(j, i);
  }

  AgentEvent advance(Time limit) {
    // Limits are k tau up to rounding; the cap keeps a far-away limit from overflowing.
    const double target = std::round(std::min(limit / tau_, 4e18));
    if (static_cast<double>(steps_) >= target) return AgentEvent::kNone;
    leap();
    return AgentEvent::kSwitch;
  }
  // Every population at rate `lambda` (one population: its rate).
  void set_lambda(double lambda) { std::fill(lambda_.begin(), lambda_.end(), lambda); }
  void set_rates(const RateControl& rates) {
    for (int q = 0; q < rates.populations(); ++q)
      lambda_[static_cast<std::size_t>(q)] = rates.lambda(q);
  }
  void resync() {}  // nothing is kept incrementally: every leap starts from the counts
  // `count` agents on the move from -> to at t = 0, before the first leap; they count in N.
  void start_in_transit(Index from, Index to, Count count) {
    buckets_.start_in_transit(buckets_.pair_of(from, to), count, *rng_);
    population_ += count;
  }
  // `count` agents on the move from -> to at t = 0, all arriving at time `arrival` > 0.
  void start_arriving(Index from, Index to, Count count, Time arrival) {
    buckets_.start_arriving(buckets_.pair_of(from, to), count, arrival);
    population_ += count;
  }

  Time time() const { return static_cast<double>(steps_) * tau_; }
  double lambda(int population = 0) const { return lambda_[static_cast<std::size_t>(population)]; }
  Count population() const { return population_; }
  const CountVector& counts() const { return counts_; }
  Count in_transit() const { return buckets_.total(); }
  void in_transit_to(CountVector& out) const { buckets_.in_transit_to(out); }
  std::uint64_t steps() const { return steps_; }
  std::uint64_t departures() const { return departures_; }
  std::uint64_t arrivals() const { return arrivals_; }
  // Agents that departed plus agents that arrived from transit (summary.json's events).
  std::uint64_t agent_events() const { return departures_ + arrivals_; }
  std::size_t bucket_slots() const { return buckets_.slots(); }
  bool conserved() const {
    return (counts_.array() >= 0).all() && counts_.sum() + buckets_.total() == population_;
  }

 private:
  void leap() {
    shares_from(counts_);
    evaluate_rates();
    release_into(arriving_);  // the arrivals of this step, spread over it
    if (scheme_ == TauLeapScheme::kMidpoint) {
      predict_midpoint();
      evaluate_rates();
    }
    joined_.setZero();
    rejoin_.setZero();
    const bool midpoint = scheme_ == TauLeapScheme::kMidpoint;
    // First wave: the agents present at the start, exposed for the whole step.
    for (Index j = 0; j < n_; ++j)
      counts_[j] -= depart(j, counts_[j], tau_, midpoint ? rejoin_ : joined_);
    if (midpoint) {
      // Second wave: those who joined during the step (from transit, or by a zero-delay
      // switch), exposed for half of it on average. Their zero-delay switches join at the end.
      for (Index j = 0; j < n_; ++j) {
        const Count pool = arriving_[j] + rejoin_[j];
        joined_[j] += pool - depart(j, pool, 0.5 * tau_, joined_);
      }
    } else {
      joined_ += arriving_;
    }
    release_into(rejoin_);  // delays shorter than tau: the share that is back within the step
    joined_ += rejoin_;
    buckets_.next_step();
    counts_ += joined_;
    ++steps_;
    assert(conserved());
  }

  void shares_from(const CountVector& counts) {
    for (Index k = 0; k < n_; ++k)
      x_[k] = static_cast<double>(counts[k]) / static_cast<double>(population_);
  }

  // Empties this step's bucket of every pair into out (per destination).
  void release_into(CountVector& out) {
    out.setZero();
    for (int pair = 0; pair < buckets_.pairs(); ++pair) {
      const Count arrived = buckets_.release(pair);
      out[buckets_.to(pair)] += arrived;
      arrivals_ += static_cast<std::uint64_t>(arrived);
    }
  }

  // x at t + tau / 2 by an Euler half step from the rates at t, with half of this step's
  // arrivals from transit (they are spread over the step).
  void predict_midpoint() {
    for (std::size_t q = 0; q < lambda_.size(); ++q)
      half_[q] = 0.5 * tau_ * lambda_[q] / static_cast<double>(population_);
    Vector& mid = x_;
    for (Index k = 0; k < n_; ++k)
      mid[k] = (static_cast<double>(counts_[k]) + 0.5 * static_cast<double>(arriving_[k])) /
               static_cast<double>(population_);
    for (Index j = 0; j < n_; ++j)
      for (Index i = 0; i < n_; ++i) {
        if (i == j) continue;
        const double half = half_[static_cast<std::size_t>(layout_.population_of(j))];
        const double flow = half * static_cast<double>(counts_[j]) * rho_(j, i);
        mid[j] -= flow;
        if (buckets_.pair_of(j, i) == TransitBuckets::kNoPair) mid[i] += flow;
      }
    for (Index k = 0; k < n_; ++k) mid[k] = std::max(mid[k], 0.0);
  }

  // p = F(x_) and rho(p); RuntimeFailure when not finite (a NaN probability would silently
  // stop all switching).
  void evaluate_rates() {
    game_.payoff(x_, p_);
    protocol_.switch_probabilities(x_, p_, rho_);
    for (const auto& [j, i] : forbidden_) rho_(j, i) = 0.0;  // the agent stays instead
    if (!p_.allFinite() || !rho_.allFinite() ||
        !std::all_of(lambda_.begin(), lambda_.end(), [](double l) { return std::isfinite(l); }))
      throw RuntimeFailure("agent simulation (tau-leap): the switch rates are not finite at t = " +
                           std::to_string(time()) + " (check the payoff map)");
  }

  // The departures within `exposure` of `present` agents playing j: each leaves with
  // probability 1 - exp(-lambda r_j exposure), to i with rho_ji / r_j; those on a pair with
  // d_ji = 0 go to zero_delay[i], the others into transit. Returns how many left.
  Count depart(Index j, Count present, double exposure, CountVector& zero_delay) {
    if (present == 0) return 0;
    double r = 0.0;
    for (Index i = 0; i < n_; ++i) r += rho_(j, i);  // the diagonal is 0
    if (!(r > 0.0)) return 0;
    const double lambda = lambda_[static_cast<std::size_t>(layout_.population_of(j))];
    const double leave = -std::expm1(-lambda * r * exposure) / r;
    const Count left = draw_multinomial(
        *rng_, present, n_, [&](Index i) { return leave * rho_(j, i); }, moved_.data());
    departures_ += static_cast<std::uint64_t>(left);
    for (Index i = 0; i < n_; ++i) {
      if (moved_[i] == 0) continue;
      const int pair = buckets_.pair_of(j, i);
      if (pair == TransitBuckets::kNoPair)
        zero_delay[i] += moved_[i];
      else
        buckets_.depart(pair, moved_[i], *rng_);
    }
    return left;
  }

  GameModel game_;
  ProtocolModel protocol_;
  TransitBuckets buckets_;
  Engine* rng_;
  CountVector counts_;
  CountVector arriving_;  // from transit during this step
  CountVector rejoin_;    // zero-delay switches of the first wave; then delays < tau
  CountVector joined_;    // agents joining each strategy at the end of the step
  CountVector moved_;     // departures j -> i of the strategy being processed
  Index n_;
  Count population_;
  Vector x_, p_;  // the state the rates are evaluated at, and its payoffs
  Matrix rho_;    // rho_(j, i): switch probability j -> i at p_
  std::vector<std::pair<Index, Index>> forbidden_;  // moves j -> i whose rho_ is set to 0
  Layout layout_;
  std::vector<double> lambda_;  // per population
  std::vector<double> half_ =
      std::vector<double>(lambda_.size());  // tau lambda / 2N, per population
  double tau_;
  TauLeapScheme scheme_;
  std::uint64_t steps_ = 0;
  std::uint64_t departures_ = 0;
  std::uint64_t arrivals_ = 0;
};

// Builds the engine for the problem's game and protocols (the one std::visit; several
// populations run their protocols block by block: BlockProtocols) and calls f(engine); returns
// what f returns.
template <class F>
decltype(auto) with_tau_leap_engine(const Problem& problem, const CountVector& initial,
                                    const std::vector<double>& lambda, double tau,
                                    TauLeapScheme scheme, Engine& rng, F&& f) {
  const Game game = flat_game(problem);
  const Delays delays = flat_delays(problem);
  if (problem.population_count() > 1) {
    std::vector<Protocol> protocols;
    for (const Population& population : problem.populations)
      protocols.push_back(population.protocol);
    BlockProtocols blocks(problem.layout(), std::move(protocols));
    return std::visit(
        [&](const auto& g) -> decltype(auto) {
          TauLeapEngine<std::decay_t<decltype(g)>, BlockProtocols> engine(
              g, blocks, delays, problem.layout(), initial, lambda, tau, scheme, rng);
          return f(engine);
        },
        game.model());
  }
  return std::visit(
      [&](const auto& g, const auto& protocol) -> decltype(auto) {
        TauLeapEngine<std::decay_t<decltype(g)>, std::decay_t<decltype(protocol)>> engine(
            g, protocol, delays, problem.layout(), initial, lambda, tau, scheme, rng);
        return f(engine);
      },
      game.model(), problem.populations.front().protocol.model());
}

// One population at rate `lambda`.
template <class F>
decltype(auto) with_tau_leap_engine(const Problem& problem, const CountVector& initial,
                                    double lambda, double tau, TauLeapScheme scheme, Engine& rng,
                                    F&& f) {
  return with_tau_leap_engine(problem, initial, std::vector<double>{lambda}, tau, scheme, rng,
                              std::forward<F>(f));
}

}  // namespace popsim
