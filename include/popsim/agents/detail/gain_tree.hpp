// The Smith and pairwise switch rates of many strategies in O(log n) per changed payoff or
// count: a segment tree over the strategies in ascending payoff order. The exact simulator needs
// the total T = sum_{i,j} c_i w_j [p_j - p_i]_+ (c_i agents play i; w_j is the destination
// weight: 1 for Smith, the count c_j for pairwise) and a pair (i, j) drawn with probability
// c_i w_j [p_j - p_i]_+ / T. Each node aggregates a run of strategies consecutive in payoff
// order; two runs L (lower payoffs) and R combine with the pairs across them,
//   sum_{i in L, j in R} c_i w_j (p_j - p_i) = C_L A_R + W_R (B_L + C_L (lo_R - hi_L)),
// where A_R = sum_R w_j (p_j - lo_R) and B_L = sum_L c_i (hi_L - p_i). Every term is >= 0 and
// every difference is between payoffs in order, so nothing cancels (the same care as
// kernel_detail::gains_from_above) and each node is recomputed from its children, so rounding
// never accumulates. A payoff that changes moves to its new rank by swaps with its neighbours
// (an event changes payoffs by O(1 / N): almost always no swap at all).
//
// Both weights are whole numbers (W: Smith's strategies in the run, fixed by the ranks it
// spans; pairwise's agents in it, its count), so a node holds six doubles and the draw of the
// pair needs a single uniform without a chain of rescalings: the pair is drawn by one descent to
// the node where i and j part, where it is in one of the three terms of the cross sum. Each term
// is a product of a weight over L and one over R, one of them whole: u / (the other weight)
// splits into an agent's (or destination's) number, its integer part, and a uniform fraction,
// independent of it, for the other side. The two descents below that node then run
// side by side, not one after the other, and the one by number is exact (integers in doubles).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "popsim/core/types.hpp"

namespace popsim {

// CountWeights = false: w_j = 1 (Smith); true: w_j = c_j (pairwise).
template <bool CountWeights>
class GainTree {
 public:
  explicit GainTree(Index n)
      : n_(static_cast<std::size_t>(n)),
        leaves_(std::bit_ceil(std::max<std::size_t>(n_, 2))),
        nodes_(2 * leaves_),
        strategies_(2 * leaves_, 0.0),
        at_(n_),
        rank_(n_) {
    for (std::size_t k = 0; k < n_; ++k) strategies_[leaves_ + k] = 1.0;
    for (std::size_t k = leaves_; k-- > 1;)
      strategies_[k] = strategies_[2 * k] + strategies_[2 * k + 1];
  }

  // Rebuilds from scratch: counts c, payoffs p.
  template <class C, class P>
  void rebuild(const C& c, const P& p) {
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
      leaf.lo = leaf.hi = p[i];
    }
    for (std::size_t k = leaves_; k-- > 1;) combine(k);
    dirty_size_ = 0;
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
    const std::size_t k = rank_[static_cast<std::size_t>(i)];
    nodes_[leaves_ + k].count = count;
    touch(k);
  }

  // Recomputes the nodes above every leaf changed since the last commit. Up to four changed
  // leaves (an event's count and the payoffs it moved, in the common case) climb to the root
  // side by side, one level at a time (the leaves all sit at one depth, so a level's nodes are
  // final before their parents are recomputed), recomputing a node shared by two paths twice:
  // a loop of fixed length and no data-dependent branch (sorting the leaves and merging the
  // paths measured slower: its branches were mispredicted). More: level by level, each node
  // once; more than the list holds (swaps): every node.
  void commit() {
    switch (dirty_size_) {
      case 0:
        return;
      case 1:
        climb<1>();
        break;
      case 2:
        climb<2>();
        break;
      case 3:
        climb<3>();
        break;
      case 4:
        climb<4>();
        break;
      default:
        recompute_above_dirty();
    }
    dirty_size_ = 0;
  }

  double total() const { return nodes_[1].total; }
  // The destination weight of every strategy: n (Smith), the agents in the game (pairwise).
  double total_weight() const { return weight(1); }

  // The pair (from, to) for u uniform on [0, total()); total() > 0. Rounding that carries u
  // past a node's total takes the last positive part, so the pair always has positive weight.
  std::pair<Index, Index> sample(double u) const {
    std::size_t k = 1, span = leaves_;  // span: the ranks under k's children, below
    while (k < leaves_) {
      span /= 2;
      const std::size_t left = 2 * k, right = left + 1;
      const Node& a = nodes_[left];
      const Node& b = nodes_[right];
      if (b.empty()) {
        k = left;
        continue;
      }
      const double wb = weight(right);
      const double gap = b.lo - a.hi;
      const double parts[5] = {a.total, b.total, a.count * b.above_lo, (wb * a.count) * gap,
                               wb * a.below_hi};
      const int part = choose(parts, u);
      if (part < 2) {
        k = left + static_cast<std::size_t>(part);
        continue;
      }
      // The pair crosses from a to b.
      if (part == 2) {  // c_i w_j (p_j - lo_b): the agent's number, then j by its weight
        const double x = u / b.above_lo;  // in [0, C_a]
        const double number = std::min(std::floor(x), a.count - 1.0);
        const double base = b.lo;
        const Index j = pick(right, (x - number) * b.above_lo, [this, base](std::size_t m) {
          const Node& node = nodes_[m];
          return node.empty() ? 0.0 : node.above_lo + weight(m) * (node.lo - base);
        });
        return {agent(left, number), j};
      }
      if (part == 3) {  // c_i w_j (lo_b - hi_a): the agent's number, then j by w_j
        const double x = u / (wb * gap);  // in [0, C_a]
        const double number = std::min(std::floor(x), a.count - 1.0);
        const double to = std::min(std::floor((x - number) * wb), wb - 1.0);
        return {agent(left, number), destination(right, span, to)};
      }
      // c_i w_j (hi_a - p_i): j's number, then i by its weight below hi_a
      const double x = u / a.below_hi;  // in [0, W_b]
      const double to = std::min(std::floor(x), wb - 1.0);
      const double top = a.hi;
      const Index i = pick(left, (x - to) * a.below_hi, [this, top](std::size_t m) {
        const Node& node = nodes_[m];
        return node.empty() ? 0.0 : node.below_hi + node.count * (top - node.hi);
      });
      return {i, destination(right, span, to)};
    }
    assert(false && "sample() with total() == 0");
    return {0, 0};
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  struct Node {
    double count = 0.0;     // C: agents in the run
    double lo = kInf;       // lowest payoff (+infinity: an empty run, the padding)
    double hi = -kInf;      // highest payoff
    double above_lo = 0.0;  // A = sum w_j (p_j - lo)
    double below_hi = 0.0;  // B = sum c_i (hi - p_i)
    double total = 0.0;     // sum over pairs in the run of c_i w_j [p_j - p_i]_+
    bool empty() const { return !(lo <= hi); }
  };

  // W of node k: its strategies (Smith: fixed by the ranks it spans) or its agents.
  double weight(std::size_t k) const {
    if constexpr (CountWeights)
      return nodes_[k].count;
    else
      return strategies_[k];
  }

  void combine(std::size_t k) {
    const Node& a = nodes_[2 * k];
    const Node& b = nodes_[2 * k + 1];
    Node& s = nodes_[k];
    if (b.empty()) {  // the padding sits at the right end: a is never empty here
      s = a;
      return;
    }
    // Each level of a commit waits for the one below, so what sets its latency is how many
    // steps a child's sum passes through: the children's A, B and totals enter last, two
    // additions from the parent's (the cross sum's products meanwhile), not four.
    const double wb = weight(2 * k + 1);
    const double gap = b.lo - a.hi;
    const double above_lo = (a.above_lo + b.above_lo) + wb * (b.lo - a.lo);
    const double below_hi = (a.below_hi + b.below_hi) + a.count * (b.hi - a.hi);
    const double total =
        (a.total + b.total) + ((a.count * b.above_lo + wb * a.below_hi) + (wb * a.count) * gap);
    s.count = a.count + b.count;
    s.lo = a.lo;
    s.hi = b.hi;
    s.above_lo = above_lo;
    s.below_hi = below_hi;
    s.total = total;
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

  // Descends from node k (weight > 0) with v in [0, weight(k)]: the strategy whose leaf v falls
  // in. Right when v is past the left weight and the right one is positive: the leaf reached
  // always has a positive weight, also when rounding carries v past a node's end.
  template <class Weight>
  Index pick(std::size_t k, double v, Weight&& weight_of) const {
    while (k < leaves_) {
      const double left = weight_of(2 * k), right = weight_of(2 * k + 1);
      const bool past = v >= left && right > 0.0;
      v -= past ? left : 0.0;
      k = 2 * k + (past ? 1 : 0);
    }
    return at_[k - leaves_];
  }
  // The strategy of agent `number` (a whole number below node k's count) in rank order: exact.
  Index agent(std::size_t k, double number) const {
    while (k < leaves_) {
      const double left = nodes_[2 * k].count;
      const bool right = number >= left;
      number -= right ? left : 0.0;
      k = 2 * k + (right ? 1 : 0);
    }
    return at_[k - leaves_];
  }
  // Destination `number` (a whole number below W) of node k, whose ranks number `span`: Smith's
  // strategies in rank order (the padding sits after them), pairwise's agents.
  Index destination(std::size_t k, std::size_t span, double number) const {
    if constexpr (CountWeights) {
      return agent(k, number);
    } else {
      return at_[k * span - leaves_ + static_cast<std::size_t>(number)];
    }
  }

  template <std::size_t M>
  void climb() {
    std::size_t k[M];
    for (std::size_t e = 0; e < M; ++e) k[e] = dirty_[e];
    for (std::size_t level = leaves_; level > 1; level /= 2) {
      for (std::size_t e = 0; e < M; ++e) {
        k[e] /= 2;
        combine(k[e]);
      }
    }
  }
  // The nodes above more than four changed leaves, level by level: the changed nodes of a
  // level, sorted, give their parents in order, each recomputed once.
  void recompute_above_dirty() {
    if (dirty_size_ > kDirtyCapacity) {
      for (std::size_t k = leaves_; k-- > 1;) combine(k);
      return;
    }
    std::size_t* dirty = dirty_.data();
    std::size_t size = dirty_size_;
    std::sort(dirty, dirty + size);
    for (std::size_t level = leaves_; level > 1; level /= 2) {
      std::size_t parents = 0;
      for (std::size_t e = 0; e < size; ++e) {
        const std::size_t parent = dirty[e] / 2;
        if (parents > 0 && dirty[parents - 1] == parent) continue;
        combine(parent);
        dirty[parents++] = parent;
      }
      size = parents;
    }
  }

  // Leaf k changed. The same leaf twice in a row (a congestion game: a count and its own
  // payoff) is listed once.
  void touch(std::size_t k) {
    const std::size_t leaf = leaves_ + k;
    if (dirty_size_ > 0 && dirty_size_ <= kDirtyCapacity && dirty_[dirty_size_ - 1] == leaf) return;
    if (dirty_size_ < kDirtyCapacity) dirty_[dirty_size_] = leaf;
    ++dirty_size_;  // past the capacity: commit() recomputes every node
  }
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
  std::size_t leaves_;       // a power of two >= n; ranks n.. are empty padding
  std::vector<Node> nodes_;  // 1: the root; node k's children 2k, 2k + 1; leaves from leaves_
  std::vector<double> strategies_;  // the strategies (not padding) under each node
  std::vector<Index> at_;           // the strategy at each rank
  std::vector<std::size_t> rank_;   // each strategy's rank
  // The leaves changed since the last commit (a count and the payoffs it moved: a few), and
  // how many (more than the capacity: all of them).
  static constexpr std::size_t kDirtyCapacity = 16;
  std::array<std::size_t, kDirtyCapacity> dirty_{};
  std::size_t dirty_size_ = 0;
};

}  // namespace popsim
