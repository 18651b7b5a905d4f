// The switches j -> i (j != i) of a delay matrix that are allowed (moves across populations are
// not), ordered for the mean-field solver: pairs with a positive delay first, grouped by delay
// (every group shares one history lookup per stage), then the pairs with zero delay, whose
// departures arrive at once.
#pragma once

#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"

namespace popsim {

struct TransitPair {
  Index from;
  Index to;
  double delay;
  Index group;  // index into the distinct positive delays; -1 for zero delay
};

class TransitPairs {
 public:
  explicit TransitPairs(const Delays& delays);

  Index strategies() const { return n_; }
  Index size() const { return static_cast<Index>(pairs_.size()); }
  // Pairs [0, delayed()) have a positive delay; the rest arrive instantly.
  Index delayed() const { return group_begin_.back(); }
  Index groups() const { return static_cast<Index>(group_delay_.size()); }
  double group_delay(Index g) const { return group_delay_[static_cast<std::size_t>(g)]; }
  Index group_begin(Index g) const { return group_begin_[static_cast<std::size_t>(g)]; }
  Index group_end(Index g) const { return group_begin_[static_cast<std::size_t>(g) + 1]; }
  const TransitPair& operator[](Index k) const { return pairs_[static_cast<std::size_t>(k)]; }
  // Index of the pair j -> i; -1 when the move is not allowed.
  Index index(Index from, Index to) const;
  // The smallest positive delay; +infinity when every delay is zero.
  double min_delay() const;
  const std::vector<double>& distinct_delays() const { return group_delay_; }

 private:
  Index n_;
  std::vector<TransitPair> pairs_;
  std::vector<double> group_delay_;  // ascending
  std::vector<Index> group_begin_;   // size groups() + 1
  std::vector<Index> index_;         // n * n, -1 on the diagonal
};

}  // namespace popsim
