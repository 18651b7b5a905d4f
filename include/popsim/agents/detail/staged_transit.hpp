// The agents in transit when every random transit time is phase type: exponential, or Erlang of
// k stages (a sum of k independent exponential stages of rate k / mean). Instead of arrival
// times the store counts, per move (j, i) and stage s = 1..k, the agents in that stage. Each of
// them leaves its stage at rate k / mean of its move, independently of everything else, so the
// store is a set of competing exponential clocks of total rate S = sum of count * k / mean; its
// next event (a stage completion; from the last stage, an arrival into i) comes after an
// exponential time of rate S. The store keeps that time as a residual unit exponential, as the
// exact engine keeps its revision clock: a departure at time t consumes S (t - last change) of
// it and raises S; by memorylessness this is exact. Each trip is therefore exactly Erlang
// (exponential for k = 1), the law the calendar of random_transit.hpp samples, with other draws.
//
// Per stage completion: one exponential, one uniform, a scan of the distinct stage rates k / mean
// (the classes), a Fenwick-tree descent over the pairs (grouped by class) and a scan of the
// pair's k stage counts, all without data-dependent branches (which agent completes is random:
// a branch per step would be mispredicted about half the time, which is what this store costs
// per event otherwise); per departure and arrival also a Fenwick update. It keeps no arrival
// times, but has k events per trip, hence kMaxStages; and a scan per event over the classes,
// hence kMaxRates. Which store an engine takes is chosen in transit_store.hpp only: these
// counted stages for exponential trips (measured faster than the calendar of arrival times for
// k = 1, slower from k = 2 on), when they fit; the calendar otherwise (a fixed pair among
// random ones included).
#pragma once

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>
#include <vector>

#include "popsim/agents/detail/transit_pairs.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

class StagedTransit : public TransitPairs {
 public:
  // The most stages a pair can hold (its stage counts are kMaxStages wide). Which laws take
  // this store is chosen by transit_store_for: a trip costs k stage events here against one
  // push and pop of the calendar plus k exponentials there (bench/RESULTS.md, issue 17).
  static constexpr int kMaxStages = 8;
  // Distinct stage rates k / mean: each stage event scans them.
  static constexpr int kMaxRates = 16;

  // Whether every allowed move with a positive mean has an exponential or Erlang law of at most
  // kMaxStages stages, with at most kMaxRates distinct stage rates among them (and at least one
  // such move).
  static bool fits(const Delays& delays);

  // One pair per allowed ordered pair (j, i), j != i, with d(j, i) > 0; draws from rng.
  StagedTransit(const Delays& delays, Engine& rng);

  // The time of the next stage completion, +infinity when nobody is in transit.
  double next_time() const { return next_; }
  // A departure on `queue` at time t (not after next_time()): the agent enters stage 1.
  void depart(int queue, double t) {
    advance_clock(t);
    ++stage_count(queue)[0];
    joined(queue, 1);
  }
  // `count` agents on `queue` at t = 0, before any event, found on the road: each in a stage
  // drawn uniformly (the renewal residual of an Erlang trip, model/transit_residual.hpp).
  void start_in_transit(int queue, Count count);
  // The stage completion at next_time(): its queue when it was an arrival (the agent left the
  // last stage and the store), else kNoQueue (the agent moved on to its next stage).
  int complete_stage();

  Count total() const { return total_; }
  Count size(int queue) const { return count_[static_cast<std::size_t>(queue)]; }
  void in_transit_to(CountVector& out) const;
  std::uint64_t storage_bytes() const {
    return (tree_.capacity() + stages_held_.capacity()) * sizeof(Count);
  }
  // What storage_bytes() is for these delays, whatever the number of agents (memory_estimate).
  static std::uint64_t bytes_for(const Delays& delays);
  // Stage completions so far that were not arrivals (the moves from one stage to the next).
  std::uint64_t stage_steps() const { return stage_steps_; }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  void advance_clock(double t) {
    assert(t <= next_);
    if (rate_ > 0.0) residual_ = std::max(0.0, residual_ - rate_ * (t - clock_));
    clock_ = t;
  }
  // `delta` agents joined (or left) `queue`: its counts, S and the next completion with it.
  void joined(int queue, Count delta);
  Count* stage_count(int queue) {
    return stages_held_.data() + static_cast<std::size_t>(queue) * kMaxStages;
  }
  // Fenwick tree over the slots (1-based inside): adds to one slot's count.
  void add(std::size_t slot, Count delta) {
    for (std::size_t k = slot + 1; k < tree_.size(); k += k & (~k + 1)) tree_[k] += delta;
  }
  // The class of the agent that completes a stage (u uniform on [0, S)) and u's place in it.
  std::size_t pick_class(double u, double& below, Count& agents_before) const;

  // Per pair (queue): its stage count k, class, slot in the tree; agents in it.
  std::vector<int> stages_, class_of_;
  std::vector<std::size_t> slot_of_;
  std::vector<Count> count_;
  std::vector<int> queue_at_;  // per slot: its pair (slots are ordered by class)
  // Per class of equal stage rate: the rate k / mean, its inverse, the agents in it.
  std::vector<double> class_rate_, class_inverse_;
  std::vector<Count> class_count_;
  std::vector<Count> stages_held_;  // per pair, kMaxStages entries: the agents in each stage
  std::vector<Count> tree_;  // the Fenwick tree over slots, padded to a power of 2; [0] unused
  std::size_t top_bit_ = 0;  // half the padded size: the descent's first step
  Count total_ = 0;
  double rate_ = 0.0;     // S
  double inverse_ = 0.0;  // 1 / S (a stage step divides by nothing)
  double clock_ = 0.0;    // when residual_ was last brought up to date
  double residual_;       // unit exponential still to run before the next completion
  double next_ = kInfinity;
  std::uint64_t stage_steps_ = 0;
  Engine* rng_;
};

// Whether counted stages can hold the travellers of the exact engine of `problem` (its flat
// `delays`): StagedTransit::fits, and nobody arrives at a given time (initial.y_arrival), since
// the stages hold no arrival times. transit_store_for decides whether they take them.
bool counted_stages_fit(const Problem& problem, const Delays& delays);

}  // namespace popsim
