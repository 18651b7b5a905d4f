// The exact simulator's state and its one-event step, templated on the payoff and protocol
// kernels (chosen once, by with_exact_engine, with std::visit).
//
// Between two events the counts, hence the payoffs, hence the total switch rate
// R = lambda sum_i c_i r_i, are constant, so the next switch comes after an exponential time of
// rate R. The simulator keeps that time as a residual unit exponential E (the integrated hazard
// still to run): an arrival or a checkpoint at time s consumes R (s - t) of it, and the next
// switch is at t + E / R with the *current* R. By memorylessness this is exact whenever R
// changes (after an arrival, or when the policy changes lambda), and it costs one exponential
// per switch and none per arrival. Null revisions never need to be simulated.
//
// Per event: O(n) payoff update, O(n) or O(n log n) rates, O(n) selection, O(log g) for the
// next arrival with fixed delays (g FIFOs: the distinct delays, n - 1 for |i - j| d; the six
// pairs of the three-strategy engine); no allocation once the transit storage has grown to its
// peak. Rates with kIncremental (GainTreeRates: Smith and pairwise on games whose count changes
// move few payoffs) instead update a tree per changed payoff and draw the pair from it: O(log n).
// Rates with kFromPayoffs (GapRates: Smith and pairwise from 14 strategies) recompute their
// total from the payoffs in rank order per event, without a chain through the strategies, and
// draw the pair themselves: O(n) with a small constant.
// With counted stages (StagedTransit) the store's next event may be a stage completion inside
// transit: advance() then goes on to the next one; the completion changes no count and is no
// event.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "popsim/agents/detail/block_rates.hpp"
#include "popsim/agents/detail/delay_queues.hpp"
#include "popsim/agents/detail/event.hpp"
#include "popsim/agents/detail/gain_tree_rates.hpp"
#include "popsim/agents/detail/gap_rates.hpp"
#include "popsim/agents/detail/pair_queues.hpp"
#include "popsim/agents/detail/payoff_kernels.hpp"
#include "popsim/agents/detail/queue_transit_view.hpp"
#include "popsim/agents/detail/random_transit.hpp"
#include "popsim/agents/detail/rate_bound.hpp"
#include "popsim/agents/detail/rate_kernels.hpp"
#include "popsim/agents/detail/staged_transit.hpp"
#include "popsim/agents/detail/transit_store.hpp"
#include "popsim/analysis/rate_control.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

// The fixed-delay store of the engine of `Size` strategies: FIFOs per pair for three (the
// paper's case), per distinct delay for every other size (transit_store.hpp says why).
template <int Size>
using FixedDelayStore = std::conditional_t<Size == 3, PairQueues, DelayQueues>;

// Size > 0 fixes the number of strategies at compile time (loops unroll); -1: any n. Transit:
// FixedDelayStore (FIFOs of arrivals per pair or per delay) for fixed delays, StagedTransit
// (counts per stage) for exponential ones, RandomTransit (a calendar queue of arrival times)
// for the other random ones; transit_store_for (transit_store.hpp) chooses.
// Bounded = false keeps the recomputation per event where the thinning against a bound would
// apply (kBounded; tests/agents/draw_ahead_test.cpp's reference loop on three strategies).
template <class Payoffs, class Rates, int Size = -1, class Transit = FixedDelayStore<Size>,
          bool Bounded = true>
class ExactEngine {
 public:
  using Counts = Eigen::Matrix<Count, Size, 1>;
  // The transit store counts agents per stage (exponential and Erlang laws).
  static constexpr bool kStaged = std::same_as<Transit, StagedTransit>;
  // Fixed delays: the arrival times are known (FIFOs per pair or per delay).
  static constexpr bool kFixedDelays =
      std::same_as<Transit, PairQueues> || std::same_as<Transit, DelayQueues>;

  ExactEngine(Payoffs payoffs, Rates rates, const Delays& delays, const CountVector& initial,
              double lambda, Engine& rng)
      : payoffs_(std::move(payoffs)),
        rates_(std::move(rates)),
        queues_(delays, rng),
        rng_(&rng),
        counts_(initial),
        n_(initial.size()),
        population_(initial.sum()),
        shares_(initial.size()),
        r_(initial.size()),
        weight_(initial.size()),
        lambda_(lambda),
        residual_(exponential1(rng)) {
    if constexpr (kBounded) bound_ = RateBound<kPairwiseBound>(rates_.rho());
    resync();
  }

  // Processes the next event if it happens at or before `limit`; otherwise moves the clock to
  // `limit` (when finite) and returns kNone. The switch-or-not decision compares hazards
  // (E against R times the time to the next arrival or limit) so that no division sits on the
  // path of arrivals.
  [[gnu::flatten]] AgentEvent advance(Time limit) {
    if constexpr (kDrawAhead) return advance_drawn_ahead(limit);
    for (;;) {  // loops only past stage completions inside transit (counted stages)
      double rate;
      if constexpr (kBounded)
        rate = lambda_ * rate_;  // the bound B (thinning: switch_one() may reject)
      else
        rate = lambda_ * rates_.scale() * total_weight_;
      const Time t_arrival = queues_.next_time();
      const bool arrival_due = t_arrival <= limit;
      const Time until = arrival_due ? t_arrival : limit;
      const double hazard = rate * (until - t_);  // NaN when rate = 0 and until = infinity
      if (residual_ < hazard) {
        t_ = std::min(t_ + residual_ / rate, until);  // min: rounding must not pass `until`
        residual_ = exponential1(*rng_);
        return switch_one() ? AgentEvent::kSwitch : AgentEvent::kNullRevision;
      }
      if (!(until < kInfinity)) return AgentEvent::kNone;  // nothing will ever happen
      residual_ = std::max(0.0, residual_ - hazard);
      t_ = until;
      if (!arrival_due) return AgentEvent::kNone;
      if (arrive()) return AgentEvent::kArrival;
    }
  }

  // advance() of the fixed-size engines with fixed delays (the paper's case). The next switch's
  // exponential and uniform are drawn right after the previous switch (the first pair at the
  // first call, after start_in_transit's draws), so the engine's stream keeps its order
  // E0 E1 U1 E2 U2 ... (nothing else draws from it between switches: fixed delays draw
  // nothing, nor do arrivals, the driver or the policies); only one pair more is drawn at the
  // end. Then the switch's time and the switching strategy (branch-free) are computed before
  // the switch-or-arrival decision, whose branch is unpredictable, and no draw waits for it;
  // the destination, whose scan branches, stays after it (computed before, it cost more:
  // bench/RESULTS.md, session 8). The same draws and the same arithmetic as the loop above:
  // the same events, bit for bit (tests/agents/draw_ahead_test.cpp).
  AgentEvent advance_drawn_ahead(Time limit) {
    if (!drawn_) draw_next_switch();
    const double rate = lambda_ * rates_.scale() * total_weight_;
    const Time t_arrival = queues_.next_time();
    const bool arrival_due = t_arrival <= limit;
    const Time until = arrival_due ? t_arrival : limit;
    const double hazard = rate * (until - t_);  // NaN when rate = 0 and until = infinity
    // The switch's time and strategy whichever way the decision goes (unused for an arrival;
    // with rate 0 they may be infinite or NaN, harmlessly).
    const Time t_switch = std::min(t_ + residual_ / rate, until);
    double within = 0.0;
    const Index from = switching_strategy(next_uniform_ * total_weight_, within);
    if (residual_ < hazard) {
      t_ = t_switch;
      const Index to = rates_.destination(n(), from, within, shares_, payoffs_.p());
      residual_ = next_exponential_;
      const bool moved = move(from, to);
      draw_next_switch();
      return moved ? AgentEvent::kSwitch : AgentEvent::kNullRevision;
    }
    if (!(until < kInfinity)) return AgentEvent::kNone;  // nothing will ever happen
    residual_ = std::max(0.0, residual_ - hazard);
    t_ = until;
    if (!arrival_due) return AgentEvent::kNone;
    arrive();  // fixed delays: the store's next event is an arrival
    return AgentEvent::kArrival;
  }

  // Agents on the move from -> to at t = 0, arriving at these times (increasing), before the
  // first event: they count in N from the start (the payoff kernel must have been built for
  // that N: with_exact_engine's `population`).
  void start_in_transit(Index from, Index to, const std::vector<double>& arrivals) {
    const int queue = queues_.queue_of(from, to);
    assert(queue >= 0);
    for (double t : arrivals) queues_.arrive_at(queue, t);
    population_ += static_cast<Count>(arrivals.size());
    resync();  // the shares are over N
  }
  // Counted stages: `count` agents on the move from -> to at t = 0, each in a stage of its own
  // drawn by the store (no arrival times to give).
  void start_in_transit(Index from, Index to, Count count) requires kStaged {
    const int queue = queues_.queue_of(from, to);
    assert(queue >= 0);
    queues_.start_in_transit(queue, count);
    population_ += count;
    resync();
  }

  // The policy's new rate, in force from now on (the residual E carries over: exact).
  void set_lambda(double lambda) { lambda_ = lambda; }
  // Every population's rate after the rate control changed one (several populations fold their
  // rates into the kernel's weights: BlockRates).
  void set_rates(const RateControl& rates) {
    if constexpr (requires(Rates & r) { r.set_lambda(0, 0.0); }) {
      for (int q = 0; q < rates.populations(); ++q) rates_.set_lambda(q, rates.lambda(q));
      refresh_rates();
    } else {
      set_lambda(rates.lambda(0));
    }
  }
  // Recomputes payoffs and rates from the counts, discarding incremental rounding. Throws
  // RuntimeFailure when they are not finite (a NaN rate would silently stop all switching).
  void resync() {
    for (Index k = 0; k < n(); ++k) shares_[k] = share_of(k);
    payoffs_.reset(n(), counts_.data());
    if constexpr (kIncremental || kFromPayoffs) rates_.rebuild(counts_, shares_, payoffs_.p());
    refresh_rates();
    if (!std::isfinite(total_weight_) || !std::isfinite(rates_.scale()))
      throw RuntimeFailure("agent simulation: the switch rates are not finite at t = " +
                           std::to_string(t_) + " (check the payoff map)");
  }

  Time time() const { return t_; }
  double lambda() const { return lambda_; }
  Count population() const { return population_; }
  const Counts& counts() const { return counts_; }
  Count in_transit() const { return queues_.total(); }
  void in_transit_to(CountVector& out) const { queues_.in_transit_to(out); }
  // The agents in transit for a predicting policy, as of time `now` (the simulator's time).
  // Fixed delays only: a departure time is then the arrival time minus the pair's delay (the
  // predictive policy is refused with random transit times, analysis/problem_check.cpp).
  QueueTransitView<Transit> transit_view(Time now) const requires kFixedDelays {
    return QueueTransitView(queues_, n(), static_cast<double>(population_), now);
  }
  const Vector& payoffs() const { return payoffs_.p(); }
  // The exact rate (with a bound in force, the rates are recomputed first).
  double switch_rate() {
    if constexpr (kBounded)
      if (stale_) refresh_rates();
    return lambda_ * rates_.scale() * total_weight_;
  }
  std::uint64_t switches() const { return switches_; }
  std::uint64_t arrivals() const { return arrivals_; }
  // Candidate switches rejected by the thinning against a bound (kBounded; no events).
  std::uint64_t rejections() const { return rejections_; }
  // The last switch, from -> to.
  Index last_from() const { return last_from_; }
  Index last_to() const { return last_to_; }
  std::uint64_t transit_bytes() const { return queues_.storage_bytes(); }
  // Counted stages: the stage completions that were not arrivals (no events), else 0.
  std::uint64_t stage_steps() const {
    if constexpr (kStaged)
      return queues_.stage_steps();
    else
      return 0;
  }
  // In-game plus in-transit agents equal N.
  bool conserved() const { return counts_.sum() + queues_.total() == population_; }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  static constexpr bool kIncremental = requires { Rates::kIncremental; };
  // The rates recompute their total from the payoffs per event and draw the pair themselves
  // (GapRates).
  static constexpr bool kFromPayoffs = requires { Rates::kFromPayoffs; };
  // The engines of fixed size with fixed delays and the protocols' kernels (the paper's three
  // strategies; two populations of three, six): draws the next switch's variates ahead
  // (advance_drawn_ahead).
  static constexpr bool kDrawAhead = Size > 0 && kFixedDelays && !kIncremental && !kFromPayoffs;
  // Thinning against a bound (rate_bound.hpp): the engine of any n (not the fixed-size ones)
  // with Smith or pairwise rates (the kernels or GapRates) on a linear or congestion game. A
  // count change updates the payoffs and a bound B on the total rate instead of the rates; the
  // rates are recomputed at the next candidate switch (or when B has grown past 1 + kTheta
  // times the last exact rate), half or fewer of the recomputations of one per event.
  static constexpr GainTotal kGainTotal = kGainTotalOf<Rates>;
  static constexpr bool kPairwiseBound = kGainTotal == GainTotal::kPairwise;
  static constexpr bool kBounded = Bounded && Size < 0 && !kIncremental &&
                                   kGainTotal != GainTotal::kNone && requires(Payoffs & p) {
    p.change_bounded(Index{}, Index{}, Count{}, 0);
  };
  // How far B may outgrow the last exact rate before it is recomputed instead (a tight bound
  // rejects little; the law does not depend on it). bench/RESULTS.md, session 9.
  static constexpr double kTheta = 0.05;
  // Fixed-size storage when Size > 0 (Eigen's Dynamic is -1): held inline, no indirection.
  using Doubles = Eigen::Matrix<double, Size, 1>;

  Index n() const {
    if constexpr (Size > 0)
      return Size;
    else
      return n_;
  }

  double share_of(Index k) const {
    return static_cast<double>(counts_[k]) / static_cast<double>(population_);
  }

  void change_count(Index k, int delta) {
    if constexpr (kBounded)
      if (!stale_) start_bound();
    counts_[k] += delta;
    if constexpr (Rates::kUsesShares) shares_[k] = share_of(k);
    if constexpr (kBounded) {
      bound_.changed(delta, payoffs_.change_bounded(n(), k, counts_[k], delta), n());
      if constexpr (kFromPayoffs) rates_.count_changed(k, counts_[k]);
    } else if constexpr (kIncremental) {
      payoffs_.change(n(), k, counts_[k], delta,
                      [this](Index i) { rates_.payoff_changed(i, payoffs_.p()[i]); });
      rates_.count_changed(k, counts_[k], shares_[k]);
    } else {
      payoffs_.change(n(), k, counts_[k], delta);
      if constexpr (kFromPayoffs) rates_.count_changed(k, counts_[k]);
    }
  }

  void refresh_rates() {
    if constexpr (kIncremental) {
      rates_.commit();
      total_weight_ = rates_.total();
    } else if constexpr (kFromPayoffs) {
      total_weight_ = rates_.update(payoffs_.p());
    } else {
      recompute_weights();
    }
    if constexpr (kBounded) {
      rate_ = exact_rate_ = rates_.scale() * total_weight_;
      stale_ = false;
    }
  }

  // The bound from the exact state before a count change (the rates are current): S and the
  // payoffs' spread, O(n) once per run of count changes between two recomputations.
  void start_bound() {
    Count in_game = 0;
    double low = payoffs_.p()[0], high = low;
    for (Index i = 0; i < n(); ++i) {
      in_game += counts_[i];
      low = std::min(low, payoffs_.p()[i]);
      high = std::max(high, payoffs_.p()[i]);
    }
    bound_.start(rate_, static_cast<double>(in_game), high - low);
    stale_ = true;
  }

  // After an event's count changes: the bound, or the exact rates when the bound has outgrown
  // the last exact rate by more than kTheta (NaN included) or when there is no bound.
  void rates_after_change() {
    if constexpr (kBounded) {
      rate_ = bound_.rate();
      if (!(rate_ <= (1.0 + kTheta) * exact_rate_)) refresh_rates();
    } else {
      refresh_rates();
    }
  }

  void recompute_weights() {
    rates_.compute(n(), shares_, payoffs_.p(), r_.data());
    double total = 0.0;
    for (Index i = 0; i < n(); ++i) {
      weight_[i] = static_cast<double>(counts_[i]) * r_[i];
      total += weight_[i];
    }
    total_weight_ = total;
  }

  // The store's next event: an arrival (true), or with counted stages possibly a stage
  // completion that keeps the agent in transit (false: nothing else changes).
  bool arrive() {
    int queue;
    if constexpr (kStaged) {
      queue = queues_.complete_stage();
      if (queue == Transit::kNoQueue) return false;
    } else {
      queue = queues_.arrive();
    }
    change_count(queues_.to(queue), +1);
    rates_after_change();
    ++arrivals_;
    assert(conserved());
    return true;
  }

  // Picks the pair (i, j) with probability c_i rho_ij / sum: one uniform for both; false when
  // the move is forbidden (its probability is 0: the agent stays, by thinning). `from` is
  // the number of cumulative weights at or below u, counted without branches (conditional
  // moves): which strategy switches is random, so a branch per strategy would be mispredicted
  // about half the time.
  // With a bound B in force (kBounded) the candidate is first thinned: the rates are made
  // exact (total R), and the candidate is rejected when U B >= R (probability 1 - R / B: the
  // agent does not revise; no event, nothing changes); else U B is uniform on [0, R) and
  // selects the pair as the exact uniform would.
  bool switch_one() {
    double u;
    if constexpr (kBounded) {
      const double candidate = uniform01(*rng_) * rate_;
      if (stale_) refresh_rates();  // now rate_ = R
      if (!(candidate < rate_)) {
        ++rejections_;
        return false;
      }
      u = candidate / rates_.scale();
    } else {
      u = uniform01(*rng_) * total_weight_;
    }
    if constexpr (kIncremental || kFromPayoffs) {
      const auto [from, to] = rates_.sample(u);
      return move(from, to);
    } else {
      double within = 0.0;
      const Index from = switching_strategy(u, within);
      return move(from, rates_.destination(n(), from, within, shares_, payoffs_.p()));
    }
  }

  // The strategy whose cumulative weight u falls in; `within`: u's place in its weight, per
  // agent (in [0, r_from)).
  Index switching_strategy(double u, double& within) const {
    Index from = 0;
    double below = 0.0, cumulative = 0.0;  // below: the cumulative weight before `from`
    for (Index i = 0; i + 1 < n(); ++i) {
      cumulative += weight_[i];
      const bool past = u >= cumulative;
      from += past ? 1 : 0;
      below = past ? cumulative : below;
    }
    // Zero weights are skipped by construction; only rounding (u at the total) can land past
    // the last positive weight, and then that one is taken.
    if (!(weight_[from] > 0.0)) from = last_positive_weight(below);
    within = std::clamp(u - below, 0.0, weight_[from]) / static_cast<double>(counts_[from]);
    return from;
  }

  // An agent of `from` switches to `to`: it joins at once or enters transit; false (and nothing
  // changes) when the move is forbidden.
  bool move(Index from, Index to) {
    assert(to != from);  // a positive weight always has a destination other than itself
    const int queue = queues_.queue_of(from, to);
    if (queue == Transit::kForbidden) return false;
    last_from_ = from;
    last_to_ = to;
    change_count(from, -1);
    if (queue == Transit::kNoQueue)
      change_count(to, +1);
    else
      queues_.depart(queue, t_);
    rates_after_change();
    ++switches_;
    assert(conserved());
    return true;
  }

  // The next switch's residual exponential and selection uniform, in the order switch_one
  // draws them.
  void draw_next_switch() {
    next_exponential_ = exponential1(*rng_);
    next_uniform_ = uniform01(*rng_);
    drawn_ = true;
  }

  // The last strategy with a positive weight, and the cumulative weight before it.
  Index last_positive_weight(double& below) const {
    Index last = 0;
    for (Index i = 0; i < n(); ++i)
      if (weight_[i] > 0.0) last = i;
    below = 0.0;
    for (Index i = 0; i < last; ++i) below += weight_[i];
    return last;
  }

  Payoffs payoffs_;
  Rates rates_;
  Transit queues_;
  Engine* rng_;
  Counts counts_;
  Index n_;
  Count population_;
  Vector shares_;   // c / N (current only at resync unless Rates::kUsesShares)
  Doubles r_;       // raw weights: r_i = rates_.scale() * r_[i]
  Doubles weight_;  // c_i r_[i]
  double total_weight_ = 0.0;
  // kBounded: the rate in force without lambda (the bound B, or the exact rate when !stale_),
  // the last exact rate, whether the rates are stale, and the bound's state.
  double rate_ = 0.0;
  double exact_rate_ = 0.0;
  bool stale_ = false;
  RateBound<kPairwiseBound> bound_{0.0};
  std::uint64_t rejections_ = 0;
  double lambda_;
  Time t_ = 0.0;
  double residual_;  // unit exponential still to run before the next switch
  // Drawn ahead (kDrawAhead): the next switch's exponential and uniform, once drawn_.
  double next_exponential_ = 0.0;
  double next_uniform_ = 0.0;
  bool drawn_ = false;
  std::uint64_t switches_ = 0;
  std::uint64_t arrivals_ = 0;
  Index last_from_ = -1;
  Index last_to_ = -1;
};

// Builds the engine with the transit store chosen for its delays (transit_store_for) and calls
// f(engine): fixed delays the FIFOs (per pair for Size == 3, per delay otherwise: transit_store_for
// gives kPairQueues exactly to the three-strategy engine), exponential ones counted stages, other
// random ones the calendar queue.
template <class P, class R, int Size = -1, class F>
decltype(auto) run_exact_engine(P payoffs, R rates, const Delays& delays, TransitStore store,
                                const CountVector& initial, double lambda, Engine& rng, F&& f) {
  if (store == TransitStore::kStages) {
    ExactEngine<P, R, Size, StagedTransit> engine(std::move(payoffs), std::move(rates), delays,
                                                  initial, lambda, rng);
    return f(engine);
  }
  if (store == TransitStore::kCalendar) {
    ExactEngine<P, R, Size, RandomTransit> engine(std::move(payoffs), std::move(rates), delays,
                                                  initial, lambda, rng);
    return f(engine);
  }
  assert(store == (Size == 3 ? TransitStore::kPairQueues : TransitStore::kDelayQueues));
  ExactEngine<P, R, Size, FixedDelayStore<Size>> engine(std::move(payoffs), std::move(rates),
                                                        delays, initial, lambda, rng);
  return f(engine);
}

// Several populations: UniformBlockRates when they all use one kind of protocol (fixed sizes
// for two populations of three strategies, the common classes case), else BlockRates.
template <class F>
decltype(auto) with_block_engine(const Problem& problem, const Game& game, const Delays& delays,
                                 const CountVector& initial, Count population,
                                 const std::vector<double>& lambda, Engine& rng, F&& f) {
  const Layout layout = problem.layout();
  const TransitStore store = transit_store_for(problem, delays);
  bool uniform = true, two_by_three = layout.populations() == 2;
  for (int q = 0; q < layout.populations(); ++q) {
    const auto& model = problem.populations[static_cast<std::size_t>(q)].protocol.model();
    uniform = uniform && model.index() == problem.populations.front().protocol.model().index();
    two_by_three = two_by_three && layout.block(q).size == 3;
  }
  return std::visit(
      [&](const auto& g, const auto& first) -> decltype(auto) {
        auto payoffs = make_payoff_kernel(g, population);
        using P = decltype(payoffs);
        using Model = std::decay_t<decltype(first)>;
        using Kernel = typename Model::Kernel;
        if (uniform) {
          std::vector<Kernel> kernels;
          for (int q = 0; q < layout.populations(); ++q)
            kernels.emplace_back(
                std::get<Model>(problem.populations[static_cast<std::size_t>(q)].protocol.model()),
                layout.block(q).size);
          if (two_by_three) {
            using R = UniformBlockRates<Kernel, 3>;
            return run_exact_engine<P, R, 6>(payoffs, R(layout, std::move(kernels), lambda), delays,
                                             store, initial, 1.0, rng, f);
          }
          using R = UniformBlockRates<Kernel>;
          return run_exact_engine<P, R>(payoffs, R(layout, std::move(kernels), lambda), delays,
                                        store, initial, 1.0, rng, f);
        }
        std::vector<AnyKernel> kernels;
        for (int q = 0; q < layout.populations(); ++q)
          kernels.emplace_back(problem.populations[static_cast<std::size_t>(q)].protocol,
                               layout.block(q).size);
        return run_exact_engine<P, BlockRates>(payoffs,
                                               BlockRates(layout, std::move(kernels), lambda),
                                               delays, store, initial, 1.0, rng, f);
      },
      game.model(), problem.populations.front().protocol.model());
}

namespace exact_detail {

// Games and protocols with incremental rates (GainTreeRates) and rates in payoff order
// (GapRates): Smith and pairwise on linear and congestion games.
template <class Game, class Protocol>
inline constexpr bool kHasGainTree =
    (std::is_same_v<Game, LinearGame> ||
     std::is_same_v<Game, CongestionGame>)&&(std::is_same_v<Protocol, Smith> ||
                                             std::is_same_v<Protocol, Pairwise>);

// From this many strategies the incremental rates beat the rates in payoff order (GapRates):
// BM_ExactRates on the cyclic game, session 8, even at 48 to 56 strategies (GapRates about 5 %
// faster at 48), the tree 1.1x faster at 64 and 1.3x at 100 (bench/RESULTS.md).
inline constexpr Index kGainTreeMinimum = 56;

// From this many strategies the rates in payoff order (GapRates) beat the kernels' loops
// (sorting and sums strategy by strategy); the gain tree, where it is taken, comes first
// (bench/RESULTS.md).
inline constexpr Index kGapRatesMinimum = 14;

// Whether to take the incremental rates: many strategies, and a count change moves few
// payoffs (a quarter of them at most: each costs O(log n) tree updates).
inline bool moves_few_payoffs(const LinearGame& game) {
  const Index n = game.size();
  return n >= kGainTreeMinimum && 4 * SparseLinearPayoffs::max_column_entries(game) <= n;
}
inline bool moves_few_payoffs(const CongestionGame& game) {
  return game.size() >= kGainTreeMinimum;
}

inline SparseLinearPayoffs incremental_payoffs(const LinearGame& game, Count population) {
  return {game, population};
}
inline CongestionPayoffs incremental_payoffs(const CongestionGame& game, Count population) {
  return {game, population};
}

}  // namespace exact_detail

// Builds the engine for the problem's game and protocols (the one std::visit; three strategies
// of one population, the paper's case, get a fixed-size engine; several populations run their
// kernels block by block: BlockRates) with the populations' rates `lambda`, and calls
// f(engine); returns what f returns. `population`: all N agents, the in-game `initial` ones and
// those that f puts in transit at t = 0 (start_in_transit) before the first event: the payoffs
// are of shares of N.
template <class F>
decltype(auto) with_exact_engine(const Problem& problem, const CountVector& initial,
                                 Count population, const std::vector<double>& lambda, Engine& rng,
                                 F&& f) {
  const Game game = flat_game(problem);
  const Delays delays = flat_delays(problem);
  const TransitStore store = transit_store_for(problem, delays);
  if (problem.population_count() > 1)
    return with_block_engine(problem, game, delays, initial, population, lambda, rng,
                             std::forward<F>(f));
  return std::visit(
      [&](const auto& g, const auto& protocol) -> decltype(auto) {
        auto payoffs = make_payoff_kernel(g, population);
        auto rates = make_rate_kernel(protocol, game.size());
        using P = decltype(payoffs);
        using R = decltype(rates);
        if constexpr (exact_detail::kHasGainTree<std::decay_t<decltype(g)>,
                                                 std::decay_t<decltype(protocol)>>) {
          if (exact_detail::moves_few_payoffs(g)) {
            auto sparse = exact_detail::incremental_payoffs(g, population);
            auto tree = make_gain_tree_rates(protocol, game.size());
            return run_exact_engine<decltype(sparse), decltype(tree)>(
                std::move(sparse), std::move(tree), delays, store, initial, lambda.front(), rng, f);
          }
          if (game.size() >= exact_detail::kGapRatesMinimum) {
            auto gaps = make_gap_rates(protocol, game.size());
            return run_exact_engine<P, decltype(gaps)>(payoffs, std::move(gaps), delays, store,
                                                       initial, lambda.front(), rng, f);
          }
        }
        if (game.size() == 3)
          return run_exact_engine<P, R, 3>(payoffs, rates, delays, store, initial, lambda.front(),
                                           rng, f);
        return run_exact_engine<P, R>(payoffs, rates, delays, store, initial, lambda.front(), rng,
                                      f);
      },
      game.model(), problem.populations.front().protocol.model());
}

// Everyone in the game at t = 0.
template <class F>
decltype(auto) with_exact_engine(const Problem& problem, const CountVector& initial,
                                 const std::vector<double>& lambda, Engine& rng, F&& f) {
  return with_exact_engine(problem, initial, initial.sum(), lambda, rng, std::forward<F>(f));
}

// One population at rate `lambda`.
template <class F>
decltype(auto) with_exact_engine(const Problem& problem, const CountVector& initial, double lambda,
                                 Engine& rng, F&& f) {
  return with_exact_engine(problem, initial, std::vector<double>{lambda}, rng, std::forward<F>(f));
}

}  // namespace popsim
