// The Smith and pairwise switch rates of many strategies in O(log n) per changed payoff or
// count: a segment tree over the strategies in ascending payoff order. The exact simulator needs
// the total T = sum_{i,j} c_i w_j [p_j - p_i]_+ (c_i agents play i; w_j is the destination
// weight: 1 for Smith, x_j for pairwise) and a pair (i, j) drawn with probability
// c_i w_j [p_j - p_i]_+ / T. Each node aggregates a run of strategies consecutive in payoff
// order; two runs L (lower payoffs) and R combine with the pairs across them,
//   sum_{i in L, j in R} c_i w_j (p_j - p_i) = C_L A_R + W_R (B_L + C_L (lo_R - hi_L)),
// where A_R = sum_R w_j (p_j - lo_R) and B_L = sum_L c_i (hi_L - p_i). Every term is >= 0 and
// every difference is between payoffs in order, so nothing cancels (the same care as
// kernel_detail::gains_from_above) and each node is recomputed from its children, so rounding
// never accumulates. A payoff that changes moves to its new rank by swaps with its neighbours
// (an event changes payoffs by O(1 / N): almost always no swap at all).
//
// Drawing the pair descends the tree once: at the node where i and j part, the pair is in one
// of the three terms of the cross sum, and each term is a product of a weight over L and one
// over R, drawn one after the other from the same uniform.
#pragma once

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "popsim/core/types.hpp"

namespace popsim {

class GainTree {
 public:
  explicit GainTree(Index n)
      : n_(static_cast<std::size_t>(n)),
        leaves_(std::bit_ceil(std::max<std::size_t>(n_, 2))),
        nodes_(2 * leaves_),
        at_(n_),
        rank_(n_) {
    dirty_.reserve(4 * n_);
    next_.reserve(4 * n_);
  }

  // Rebuilds from scratch: counts c, destination weights w, payoffs p.
  template <class C, class W, class P>
  void rebuild(const C& c, const W& w, const P& p) {
    for (std::size_t k = 0; k < n_; ++k) at_[k] = static_cast<Index>(k);
    std::sort(at_.begin(), at_.end(),
              [&](Index a, Index b) { return p[a] < p[b] || (p[a] == p[b] && a < b); });
    for (std::size_t k = 0; k < leaves_; ++k) {
      Node& leaf = nodes_[leaves_ + k];
      leaf = Node{};
      if (k >= n_) continue;
      const Index i = at_[k];
      rank_[static_cast<std::size_t>(i)] = k;
      leaf.count = static_cast<double>(c[i]);
      leaf.weight = static_cast<double>(w[i]);
      leaf.lo = leaf.hi = p[i];
    }
    for (std::size_t k = leaves_; k-- > 1;) nodes_[k] = combine(nodes_[2 * k], nodes_[2 * k + 1]);
    dirty_.clear();
  }

  // Strategy i's payoff is now `payoff`; it moves to its rank. commit() before total().
  void set_payoff(Index i, double payoff) {
    std::size_t k = rank_[static_cast<std::size_t>(i)];
    Node& leaf = nodes_[leaves_ + k];
    leaf.lo = leaf.hi = payoff;
    touch(k);
    for (; k > 0 && nodes_[leaves_ + k - 1].lo > payoff; --k) swap_ranks(k - 1);
    for (; k + 1 < n_ && nodes_[leaves_ + k + 1].lo < payoff; ++k) swap_ranks(k);
  }
  void set_count(Index i, double count) {
    nodes_[leaves_ + rank(i)].count = count;
    touch(rank(i));
  }
  void set_weight(Index i, double weight) {
    nodes_[leaves_ + rank(i)].weight = weight;
    touch(rank(i));
  }
  // Recomputes the nodes above every leaf changed since the last commit.
  void commit() {
    std::sort(dirty_.begin(), dirty_.end());
    while (!dirty_.empty() && dirty_.front() > 1) {
      next_.clear();
      for (std::size_t k : dirty_) {
        const std::size_t parent = k / 2;
        if (!next_.empty() && next_.back() == parent) continue;
        nodes_[parent] = combine(nodes_[2 * parent], nodes_[2 * parent + 1]);
        next_.push_back(parent);
      }
      dirty_.swap(next_);
    }
    dirty_.clear();
  }

  double total() const { return nodes_[1].total; }
  double total_weight() const { return nodes_[1].weight; }

  // The pair (from, to) for u uniform on [0, total()); total() > 0. Rounding that carries u
  // past a node's total takes the last positive part, so the pair always has positive weight.
  std::pair<Index, Index> sample(double u) const {
    std::size_t k = 1;
    while (k < leaves_) {
      const Node& a = nodes_[2 * k];
      const Node& b = nodes_[2 * k + 1];
      if (b.empty()) {
        k = 2 * k;
        continue;
      }
      const double gap = b.lo - a.hi;
      const double parts[5] = {a.total, b.total, a.count * b.above_lo, b.weight * a.count * gap,
                               b.weight * a.below_hi};
      const int part = choose(parts, u);
      if (part < 2) {
        k = 2 * k + static_cast<std::size_t>(part);
        continue;
      }
      // The pair crosses from a to b: i from the left weight, then j from the right one.
      const std::size_t left = 2 * k, right = 2 * k + 1;
      if (part == 2) {  // c_i w_j (p_j - lo_b)
        const auto [i, f] = pick(left, u / b.above_lo, [](const Node& m) { return m.count; });
        const double base = b.lo;
        const Index j = pick(right, f * b.above_lo, [base](const Node& m) {
                          return m.empty() ? 0.0 : m.above_lo + m.weight * (m.lo - base);
                        }).first;
        return {i, j};
      }
      if (part == 3) {  // c_i w_j (lo_b - hi_a)
        const auto [i, f] = pick(left, u / (b.weight * gap), [](const Node& m) { return m.count; });
        return {i, pick(right, f * b.weight, [](const Node& m) { return m.weight; }).first};
      }
      const double top = a.hi;  // c_i w_j (hi_a - p_i)
      const auto [i, f] = pick(left, u / b.weight, [top](const Node& m) {
        return m.empty() ? 0.0 : m.below_hi + m.count * (top - m.hi);
      });
      return {i, pick(right, f * b.weight, [](const Node& m) { return m.weight; }).first};
    }
    assert(false && "sample() with total() == 0");
    return {0, 0};
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  struct Node {
    double count = 0.0;     // C: agents in the run
    double weight = 0.0;    // W: their destination weights
    double lo = kInf;       // lowest payoff (+infinity: an empty run, the padding)
    double hi = -kInf;      // highest payoff
    double above_lo = 0.0;  // A = sum w_j (p_j - lo)
    double below_hi = 0.0;  // B = sum c_i (hi - p_i)
    double total = 0.0;     // sum over pairs in the run of c_i w_j [p_j - p_i]_+
    bool empty() const { return !(lo <= hi); }
  };

  static Node combine(const Node& a, const Node& b) {
    if (b.empty()) return a;  // the padding sits at the right end: a is never empty here
    Node s;
    const double gap = b.lo - a.hi;
    s.count = a.count + b.count;
    s.weight = a.weight + b.weight;
    s.lo = a.lo;
    s.hi = b.hi;
    s.above_lo = a.above_lo + (b.above_lo + b.weight * (b.lo - a.lo));
    s.below_hi = b.below_hi + (a.below_hi + a.count * (b.hi - a.hi));
    s.total = a.total + b.total + (a.count * b.above_lo + b.weight * (a.below_hi + a.count * gap));
    return s;
  }

  // Which of the parts u falls in, u reduced to within it. Counted without branches
  // (conditional moves): which part is drawn is random, so a branch per part would be
  // mispredicted half the time. A zero part is passed over (u >= its end, which is the previous
  // one's); past the end (rounding): the last positive part, u at its end.
  template <std::size_t M>
  static int choose(const double (&parts)[M], double& u) {
    int index = 0;
    double below = 0.0, cumulative = 0.0;
    for (std::size_t c = 0; c + 1 < M; ++c) {
      cumulative += parts[c];
      const bool past = u >= cumulative;
      index += past ? 1 : 0;
      below = past ? cumulative : below;
    }
    if (parts[index] > 0.0 && u - below < parts[index]) {
      u -= below;
      return index;
    }
    return last_positive(parts, u);
  }
  template <std::size_t M>
  static int last_positive(const double (&parts)[M], double& u) {
    for (int c = static_cast<int>(M); c-- > 0;) {
      if (parts[c] > 0.0) {
        u = parts[c];
        return c;
      }
    }
    assert(false && "no positive part");
    u = 0.0;
    return 0;
  }

  // Descends from node k with v in [0, weight(k)): the strategy whose leaf v falls in, and v
  // rescaled to [0, 1] within that leaf's weight.
  template <class Weight>
  std::pair<Index, double> pick(std::size_t k, double v, Weight&& weight) const {
    while (k < leaves_) {
      const double parts[2] = {weight(nodes_[2 * k]), weight(nodes_[2 * k + 1])};
      k = 2 * k + static_cast<std::size_t>(choose(parts, v));
    }
    const double w = weight(nodes_[k]);
    return {at_[k - leaves_], std::clamp(v / w, 0.0, 1.0)};
  }

  std::size_t rank(Index i) const { return rank_[static_cast<std::size_t>(i)]; }
  void touch(std::size_t k) { dirty_.push_back(leaves_ + k); }
  // Exchanges the strategies at ranks k and k + 1.
  void swap_ranks(std::size_t k) {
    const std::size_t next = k + 1;
    std::swap(nodes_[leaves_ + k], nodes_[leaves_ + next]);
    std::swap(at_[k], at_[next]);
    rank_[static_cast<std::size_t>(at_[k])] = k;
    rank_[static_cast<std::size_t>(at_[next])] = next;
    touch(k);
    touch(next);
  }

  std::size_t n_;
  std::size_t leaves_;             // a power of two >= n; ranks n.. are empty padding
  std::vector<Node> nodes_;        // 1: the root; node k's children 2k, 2k + 1; leaves from leaves_
  std::vector<Index> at_;          // the strategy at each rank
  std::vector<std::size_t> rank_;  // each strategy's rank
  std::vector<std::size_t> dirty_, next_;  // nodes to recompute (commit)
};

}  // namespace popsim
