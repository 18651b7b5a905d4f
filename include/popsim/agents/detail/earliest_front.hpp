// Which of several sorted queues of arrivals holds the earliest one. Each slot is a queue whose
// front is an arrival (time, key), key its transit queue; the earliest is the least time, ties
// to the lower key (the exact engine's order of arrivals). Slots enter when they become
// non-empty and mostly only the earliest one changes afterwards (its front arrives), so two
// operations carry the load: insert a slot and advance the top; a slot's front that became
// earlier (a rare tie, or agents placed in transit at t = 0) has its own, slower, operation.
// Up to kScanLimit slots a branch-free scan of the fronts is cheapest; beyond that, a binary
// heap over the non-empty slots, O(log slots) per operation.
//
// kKeyIsSlot: every slot's key is the slot itself (PairQueues: a FIFO per transit queue), so the
// scan compares times only, strictly, in slot order, and keeps no keys: measured about 4 ns per
// event faster on the three-strategy engine than comparing (time, key) (bench/RESULTS.md, "Session
// 8: two transit stores"). Otherwise (DelayQueues: a FIFO per delay holds many transit queues) the
// key of each slot's front breaks ties.
#pragma once

#include <algorithm>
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
      heap_.reserve(static_cast<std::size_t>(slots));  // never reallocates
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
      heap_push(head);
      best_ = heap_.front();
    }
  }
  // The earliest slot's front left; (time, key) is its new front, time +infinity when it is now
  // empty.
  void advance_top(double time, int key) {
    const Head head{time, key, best_.slot};
    if (scan_) {
      set_front(head);
      rescan();
    } else {
      if (time < kNever)
        heap_replace_top(head);
      else
        heap_pop();
      best_ = heap_.empty() ? Head{kNever, 0, 0} : heap_.front();
    }
  }
  // The front of non-empty `slot` became earlier: it is (time, key) now. O(slots) with the heap.
  void advance_earlier(int slot, double time, int key) {
    const Head head{time, key, slot};
    if (scan_) {
      set_front(head);
    } else {
      std::size_t k = 0;
      while (heap_[k].slot != slot) ++k;
      heap_sift_up(k, head);
    }
    if (earlier(head, best_)) best_ = head;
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
  void heap_push(Head head) {
    heap_.push_back(head);
    heap_sift_up(heap_.size() - 1, head);
  }
  // Puts `head` at position k and moves it up to its place.
  void heap_sift_up(std::size_t k, Head head) {
    while (k > 0) {
      const std::size_t parent = (k - 1) / 2;
      if (!earlier(head, heap_[parent])) break;
      heap_[k] = heap_[parent];
      k = parent;
    }
    heap_[k] = head;
  }
  void heap_pop() {
    const Head last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) heap_replace_top(last);
  }
  // Puts `head` at the root and sifts it down.
  void heap_replace_top(Head head) {
    const std::size_t size = heap_.size();
    std::size_t k = 0;
    for (;;) {
      std::size_t child = 2 * k + 1;
      if (child >= size) break;
      if (child + 1 < size && earlier(heap_[child + 1], heap_[child])) ++child;
      if (!earlier(heap_[child], head)) break;
      heap_[k] = heap_[child];
      k = child;
    }
    heap_[k] = head;
  }

  bool scan_;
  // The scan covers the slots up to the highest one inserted so far (a store's slot used only
  // at the start, the last one, is not scanned when it never was).
  int scanned_ = 1;
  std::vector<double> time_;  // per slot, +infinity when empty (scan mode only)
  std::vector<int> key_;      // per slot (scan mode only, unless kKeyIsSlot)
  std::vector<Head> heap_;    // the non-empty slots (heap mode only)
  Head best_{kNever, 0, 0};
};

// Fronts keyed by their transit queue (DelayQueues), and fronts that are one transit queue each
// (PairQueues).
using EarliestFront = BasicEarliestFront<false>;
using PairFront = BasicEarliestFront<true>;

}  // namespace popsim
