// The moves an exact engine's transit store keeps agents on: one queue per allowed ordered pair
// (j, i), j != i, with d(j, i) > 0, numbered row by row. The four stores (pair_queues.hpp,
// delay_queues.hpp, random_transit.hpp, staged_transit.hpp) derive from it and keep their own
// per-queue state in this numbering.
#pragma once

#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"

namespace popsim {

class TransitPairs {
 public:
  // queue_of for a move with d(j, i) == 0 (the agent joins at once).
  static constexpr int kNoQueue = -1;
  // A forbidden move (no road from j to i): the protocol's switch is not made, the agent stays.
  static constexpr int kForbidden = -2;

  explicit TransitPairs(const Delays& delays);

  // The queue of switches j -> i, kNoQueue or kForbidden.
  int queue_of(Index from, Index to) const { return queue_of_[from * n_ + to]; }
  Index from(int queue) const { return from_[queue]; }
  Index to(int queue) const { return to_[queue]; }
  int queues() const { return static_cast<int>(to_.size()); }

 protected:
  // out[i]: the agents on their way to i, given size(queue) for every queue.
  template <class Size>
  void sum_by_destination(CountVector& out, Size size) const {
    out.setZero(n_);
    for (int q = 0; q < queues(); ++q) out[to_[q]] += size(q);
  }

 private:
  Index n_;
  std::vector<int> queue_of_;
  std::vector<Index> from_, to_;
};

}  // namespace popsim
