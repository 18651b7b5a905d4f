// The switches j -> i (j != i) of a delay matrix that are allowed (moves across populations are
// not), ordered for the mean-field solver:
//   [0, grouped())          fixed delays, grouped by delay (a group shares one history lookup
//                           per stage);
//   [grouped(), in_history()) random delays by quadrature (transit_quadrature.hpp): the pair's
//                           departures are kept in the history once and read at every node's
//                           lag (readers());
//   [in_history(), delayed()) exponential and Erlang delays by the linear chain trick: the
//                           transit is k stages of extra state, z_1' = phi - (k/d) z_1,
//                           z_m' = (k/d)(z_{m-1} - z_m), arrivals (k/d) z_k (chains();
//                           propagated exactly over each step: chain_stepper.hpp);
//   [delayed(), size())     zero delay: the departures arrive at once.
#pragma once

#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"

namespace popsim {

struct TransitPair {
  Index from;
  Index to;
  double delay;  // the mean transit time
  Index group;   // index into the distinct fixed delays; -1 for the others
};

// One node of a quadrature pair: its departures at lag `lag`, in the proportion `weight`.
struct TransitReader {
  Index pair;
  double lag;
  double weight;
};

// A pair whose transit is `stages` exponential stages of rate `rate` = stages / mean; its
// stages are z[first .. first + stages) of the solver's chain state.
struct TransitChain {
  Index pair;
  int stages;
  double rate;
  Index first;
};

// How the random laws are discretised: the solver's step (the quadrature's cells scale with
// it), and whether exponential and Erlang laws use the chain trick (else the quadrature, for
// comparison).
struct TransitPlan {
  double step = 0.0;  // 0: every law must be fixed
  bool chain_trick = true;
};

class TransitPairs {
 public:
  explicit TransitPairs(const Delays& delays, const TransitPlan& plan = {});

  Index strategies() const { return n_; }
  Index size() const { return static_cast<Index>(pairs_.size()); }
  Index grouped() const { return group_begin_.back(); }
  Index in_history() const { return in_history_; }
  // Pairs [0, delayed()) have a transit; the rest arrive instantly.
  Index delayed() const { return delayed_; }
  Index groups() const { return static_cast<Index>(group_delay_.size()); }
  double group_delay(Index g) const { return group_delay_[static_cast<std::size_t>(g)]; }
  Index group_begin(Index g) const { return group_begin_[static_cast<std::size_t>(g)]; }
  Index group_end(Index g) const { return group_begin_[static_cast<std::size_t>(g) + 1]; }
  const TransitPair& operator[](Index k) const { return pairs_[static_cast<std::size_t>(k)]; }
  const TransitPair* data() const { return pairs_.data(); }  // all pairs in order, for loops
  const std::vector<TransitReader>& readers() const { return readers_; }
  const std::vector<TransitChain>& chains() const { return chains_; }
  Index chain_stages() const { return chain_stages_; }
  // out[i] = start[i] (0 when start is null) less departed[k] for every pair k from i, plus
  // arrived[k] (delayed pairs) or departed[k] (instant pairs) for every pair k to i, taken in
  // the order of k: the bytes of one loop over the pairs that updates both ends in memory, with
  // each strategy's sum kept in a register instead (that loop is a chain of stores and reloads).
  void balance(const double* start, const double* departed, const double* arrived,
               double* out) const {
    const Index* end = ends_.data();
    for (Index i = 0; i < n_; ++i) {
      double sum = start != nullptr ? start[i] : 0.0;
      for (const Index* stop = ends_.data() + ends_begin_[static_cast<std::size_t>(i) + 1];
           end != stop; ++end) {
        const Index k = *end >> 1;
        if ((*end & 1) == 0)
          sum -= departed[k];
        else
          sum += k < delayed_ ? arrived[k] : departed[k];
      }
      out[i] = sum;
    }
  }
  // Index of the pair j -> i; -1 when the move is not allowed.
  Index index(Index from, Index to) const;
  // The smallest positive fixed delay; +infinity when there is none.
  double min_delay() const;
  // The longest step the solver may take: every arrival then reads a completed step (the
  // shortest fixed delay or quadrature lag), and the chains' stages are resolved (h k / d <= 1:
  // their propagation is exact at any step, but the departures' interpolation over a step and
  // the x stages' reading of the chains' arrivals are accurate only when a stage is not passed
  // within one step; it also keeps their propagators' bands short).
  double max_step() const;
  // The longest time the history must reach back.
  double longest_lag() const;
  const std::vector<double>& distinct_delays() const { return group_delay_; }

 private:
  Index n_;
  std::vector<TransitPair> pairs_;
  std::vector<double> group_delay_;  // ascending
  std::vector<Index> group_begin_;   // size groups() + 1
  Index in_history_ = 0, delayed_ = 0;
  std::vector<TransitReader> readers_;
  std::vector<TransitChain> chains_;
  Index chain_stages_ = 0;
  std::vector<Index> index_;  // n * n, -1 on the diagonal
  // Per strategy i, ends_[ends_begin_[i] .. ends_begin_[i + 1]) are the pairs that start or end
  // at i in pair order, as 2 k (departs from i) or 2 k + 1 (arrives at i).
  std::vector<Index> ends_begin_, ends_;
};

}  // namespace popsim
