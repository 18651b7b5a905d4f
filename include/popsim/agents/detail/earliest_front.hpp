// Which transit queue holds the earliest arrival. Queues enter when they become non-empty and
// only the earliest one changes afterwards (its front arrives), so two operations suffice:
// insert a queue and advance the top. Up to kScanLimit queues (a 3-strategy game has 6) a
// branch-free scan of the fronts is cheapest; beyond that, a binary heap over the non-empty
// queues, O(log n^2) per operation. Ties go to the lower queue index in both cases.
#pragma once

#include <limits>
#include <vector>

namespace popsim {

class EarliestFront {
 public:
  static constexpr int kScanLimit = 8;

  explicit EarliestFront(int queues)
      : scan_(queues <= kScanLimit), front_(static_cast<std::size_t>(queues), kNever) {
    if (!scan_) heap_.reserve(static_cast<std::size_t>(queues));  // never reallocates
  }

  // Earliest front and its queue; +infinity (queue 0) when every queue is empty.
  double time() const { return best_time_; }
  int queue() const { return best_queue_; }

  // `queue` was empty and now has `time` at its front.
  void insert(int queue, double time) {
    if (scan_) {
      front_[static_cast<std::size_t>(queue)] = time;  // only the scan reads the fronts
      if (earlier(time, queue, best_time_, best_queue_)) set_best(time, queue);
    } else {
      heap_push({time, queue});
      set_best(heap_.front().time, heap_.front().queue);
    }
  }
  // The earliest queue's front left; `next` is its new front, +infinity when it is now empty.
  void advance_top(double next) {
    if (scan_) {
      front_[static_cast<std::size_t>(best_queue_)] = next;
      rescan();
    } else {
      if (next < kNever)
        heap_replace_top({next, best_queue_});
      else
        heap_pop();
      if (heap_.empty())
        set_best(kNever, 0);
      else
        set_best(heap_.front().time, heap_.front().queue);
    }
  }

 private:
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  struct Head {
    double time;
    int queue;
  };
  static bool earlier(double ta, int qa, double tb, int qb) {
    return ta < tb || (ta == tb && qa < qb);
  }
  static bool earlier(const Head& a, const Head& b) {
    return earlier(a.time, a.queue, b.time, b.queue);
  }
  void set_best(double time, int queue) {
    best_time_ = time;
    best_queue_ = queue;
  }
  void rescan() {
    double time = front_[0];
    int queue = 0;
    for (std::size_t q = 1; q < front_.size(); ++q) {
      const bool less = front_[q] < time;  // strict: ties keep the lower index
      time = less ? front_[q] : time;
      queue = less ? static_cast<int>(q) : queue;
    }
    set_best(time, queue);
  }
  void heap_push(Head head) {
    std::size_t k = heap_.size();
    heap_.push_back(head);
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
  std::vector<double> front_;  // per queue, +infinity when empty (scan mode only)
  std::vector<Head> heap_;     // the non-empty queues (heap mode only)
  double best_time_ = kNever;
  int best_queue_ = 0;
};

}  // namespace popsim
