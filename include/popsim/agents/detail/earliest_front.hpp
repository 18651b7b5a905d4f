// Which of several sorted queues of arrivals holds the earliest one. Each slot is a queue whose
// front is an arrival (time, key), key its transit queue; the earliest is the least time, ties
// to the lower key (the exact engine's order of arrivals; when one key is at the front of two
// slots, the slot of t = 0 and a delay's FIFO, the two arrivals are equal and either slot is
// reported). Slots enter when they become non-empty and mostly only the earliest one changes
// afterwards (its front arrives), so two operations carry the load: insert a slot and advance
// the top; a slot's front that became earlier (a rare tie, or agents placed in transit at t = 0)
// has its own operation.
// Up to kScanLimit slots a scan of the fronts is cheapest; beyond that, a tournament (winner)
// tree over the slots padded to a power of two: each inner node holds the earlier of its two
// children, so a changed front recomputes its leaf's path to the root, log2(leaves) steps of one
// comparison and two conditional moves each. It replaced a binary heap whose sift branches were
// mispredicted (which FIFO arrives next is random): 9-12 % faster per event at n = 10 to 100
// (bench/RESULTS.md, "Session 9: the earliest front as a tournament tree").
//
// kKeyIsSlot: every slot's key is the slot itself (PairQueues: a FIFO per transit queue), so the
// scan compares times only, strictly, in slot order, and keeps no keys: measured about 4 ns per
// event faster on the three-strategy engine than comparing (time, key) (bench/RESULTS.md, "Session
// 8: two transit stores"). Otherwise (DelayQueues: a FIFO per delay holds many transit queues) the
// key of each slot's front breaks ties.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

namespace popsim {

template <bool kKeyIsSlot>
class BasicEarliestFront {
 public:
  static constexpr int kScanLimit = 8;

  explicit BasicEarliestFront(int slots) : scan_(slots <= kScanLimit) {
    if (scan_) {
      time_.assign(static_cast<std::size_t>(slots), kNever);
      if constexpr (!kKeyIsSlot) key_.assign(static_cast<std::size_t>(slots), 0);
    } else {
      while (leaves_ < slots) leaves_ *= 2;
      // Empty leaves (+infinity, key 0, their slot); every inner node the earlier child, which
      // is slot 0's leaf.
      tree_.assign(2 * static_cast<std::size_t>(leaves_), Node{0, order_bits(kNever)});
      for (int s = 0; s < leaves_; ++s)
        tree_[static_cast<std::size_t>(leaves_ + s)].tag = tag(0, s);
    }
  }

  // Earliest front, its key and its slot; +infinity (key and slot 0) when every slot is empty.
  double time() const { return best_.time; }
  int key() const { return best_.key; }
  int slot() const { return best_.slot; }

  // `slot` was empty and now has (time, key) at its front.
  void insert(int slot, double time, int key) {
    const Head head{time, key, slot};
    if (scan_) {
      set_front(head);
      scanned_ = std::max(scanned_, slot + 1);
      if (earlier(head, best_)) best_ = head;
    } else {
      replay(head);
    }
  }
  // The earliest slot's front left; (time, key) is its new front, time +infinity when it is now
  // empty (the key is then 0).
  void advance_top(double time, int key) {
    const Head head{time, key, best_.slot};
    if (scan_) {
      set_front(head);
      rescan();
    } else {
      replay(head);
    }
  }
  // The front of non-empty `slot` became earlier: it is (time, key) now.
  void advance_earlier(int slot, double time, int key) {
    const Head head{time, key, slot};
    if (scan_) {
      set_front(head);
      if (earlier(head, best_)) best_ = head;
    } else {
      replay(head);
    }
  }

 private:
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  struct Head {
    double time;
    int key;
    int slot;
  };
  static bool earlier(const Head& a, const Head& b) {
    return a.time < b.time || (a.time == b.time && a.key < b.key);
  }
  void set_front(const Head& head) {
    time_[static_cast<std::size_t>(head.slot)] = head.time;
    if constexpr (!kKeyIsSlot) key_[static_cast<std::size_t>(head.slot)] = head.key;
  }
  // Time, key and slot each chosen by a conditional move (a choice of the whole Head measured
  // as a branch, mispredicted: which slot arrives next is random).
  void rescan() {
    if constexpr (kKeyIsSlot) {
      rescan_times();
      return;
    }
    const double* time = time_.data();
    const int* key = key_.data();
    double best_time = time[0];
    int best_key = key[0], best_slot = 0;
    for (int s = 1; s < scanned_; ++s) {
      // strict: ties keep the lower key; & and | rather than && and ||: no branches
      const bool less = (time[s] < best_time) | ((time[s] == best_time) & (key[s] < best_key));
      best_time = less ? time[s] : best_time;
      best_key = less ? key[s] : best_key;
      best_slot = less ? s : best_slot;
    }
    best_ = Head{best_time, best_key, best_slot};
  }
  // The scan when each key is its slot: the earliest time, ties to the lower slot (strict <).
  void rescan_times() {
    const double* time = time_.data();
    double best_time = time[0];
    int best_slot = 0;
    for (int s = 1; s < scanned_; ++s) {
      const bool less = time[s] < best_time;
      best_time = less ? time[s] : best_time;
      best_slot = less ? s : best_slot;
    }
    best_ = Head{best_time, best_slot, best_slot};
  }

  // A tree node: the earliest front below it as one 128-bit integer, (time, key, slot) from the
  // most significant end, the time by order_bits: one unsigned comparison (cmp, sbb) orders two
  // nodes by time, ties by key, then slot (a total order, whatever the shape of the tree), and
  // two conditional moves choose. Compared as doubles, GCC made the tie test a branch.
  struct Node {
    std::uint64_t tag;   // key << 32 | slot
    std::uint64_t time;  // order_bits(time)
  };
  __extension__ using Wide = unsigned __int128;
  static Wide wide(const Node& node) { return Wide{node.time} << 64 | node.tag; }
  static std::uint64_t tag(int key, int slot) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(key)) << 32 |
           static_cast<std::uint32_t>(slot);
  }
  static constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
  // A double's bits as an unsigned integer of the same order (non-negative: the sign bit set;
  // negative: every bit flipped), -0.0 as +0.0 (equal doubles, equal integers).
  static std::uint64_t order_bits(double time) {
    std::uint64_t bits = std::bit_cast<std::uint64_t>(time);
    bits = bits == kSign ? 0 : bits;
    const std::uint64_t negative =
        static_cast<std::uint64_t>(static_cast<std::int64_t>(bits) >> 63);
    return bits ^ (negative | kSign);
  }
  static double from_order_bits(std::uint64_t bits) {
    const std::uint64_t non_negative =
        static_cast<std::uint64_t>(static_cast<std::int64_t>(bits) >> 63);
    return std::bit_cast<double>(bits ^ (~non_negative | kSign));
  }
  // `head` is its slot's front now: its leaf's path to the root is recomputed, each node the
  // earlier of its two children (the one on the path just computed and its sibling): no branch
  // but the loop's, log2(leaves) iterations every time.
  void replay(const Head& head) {
    Node* tree = tree_.data();
    std::size_t k = static_cast<std::size_t>(leaves_ + head.slot);
    Wide best = Wide{order_bits(head.time)} << 64 | tag(head.key, head.slot);
    for (;;) {
      tree[k] = Node{static_cast<std::uint64_t>(best), static_cast<std::uint64_t>(best >> 64)};
      if (k == 1) break;
      const Wide sibling = wide(tree[k ^ 1]);
      best = sibling < best ? sibling : best;
      k >>= 1;
    }
    const auto g = static_cast<std::uint64_t>(best);
    best_ = Head{from_order_bits(static_cast<std::uint64_t>(best >> 64)), static_cast<int>(g >> 32),
                 static_cast<int>(g & 0xffffffffu)};
  }

  bool scan_;
  // The scan covers the slots up to the highest one inserted so far (a store's slot used only
  // at the start, the last one, is not scanned when it never was).
  int scanned_ = 1;
  std::vector<double> time_;  // per slot, +infinity when empty (scan mode only)
  std::vector<int> key_;      // per slot (scan mode only, unless kKeyIsSlot)
  int leaves_ = 1;            // tree mode: the slots padded to a power of two
  std::vector<Node> tree_;    // tree mode: node 1 the root, k's children 2k and 2k + 1, slot s's
                              // leaf leaves_ + s
  Head best_{kNever, 0, 0};
};

// Fronts keyed by their transit queue (DelayQueues), and fronts that are one transit queue each
// (PairQueues).
using EarliestFront = BasicEarliestFront<false>;
using PairFront = BasicEarliestFront<true>;

}  // namespace popsim
