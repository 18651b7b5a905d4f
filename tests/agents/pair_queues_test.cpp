// PairQueues, the fixed-delay store of the three-strategy engine: one FIFO of times per pair
// (TimeQueue), the earliest front over the pairs.
#include "popsim/agents/detail/pair_queues.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

#include "fixed_delay_store_checks.hpp"
#include "popsim/core/random.hpp"

namespace popsim {
namespace {

TEST(TimeQueue, KeepsFifoOrderAcrossBlocks) {
  TimeBlockPool pool;
  TimeQueue a, b;
  std::deque<double> expected_a, expected_b;
  double next = 0.0;
  // Two queues interleaved on one pool, growing by one per round, so that blocks are taken,
  // handed back and reused by the other queue.
  for (int round = 0; round < 2000; ++round) {
    for (int k = 0; k < 3; ++k) {
      TimeQueue& q = k == 1 ? b : a;
      std::deque<double>& e = k == 1 ? expected_b : expected_a;
      q.push_back(next, pool);
      e.push_back(next);
      next += 1.0;
    }
    ASSERT_EQ(a.front(), expected_a.front());
    a.pop_front(pool);
    expected_a.pop_front();
    if (round % 3 == 0) {
      ASSERT_EQ(b.front(), expected_b.front());
      b.pop_front(pool);
      expected_b.pop_front();
    }
  }
  EXPECT_EQ(a.size(), expected_a.size());
  EXPECT_EQ(b.size(), expected_b.size());
  for (auto* pair : {&a, &b}) {
    std::deque<double>& e = pair == &a ? expected_a : expected_b;
    while (!e.empty()) {
      ASSERT_EQ(pair->front(), e.front());
      pair->pop_front(pool);
      e.pop_front();
    }
    EXPECT_TRUE(pair->empty());
  }
}

TEST(TimeQueue, MemoryFollowsThePeakOccupancy) {
  // 100 000 times through one queue, at most 10 000 held at once: the pool holds about
  // 10 000 * 8 bytes (plus its last chunk), not 100 000.
  TimeBlockPool pool;
  TimeQueue q;
  for (int k = 0; k < 100000; ++k) {
    q.push_back(k, pool);
    if (k >= 10000) q.pop_front(pool);
  }
  const double bytes_per_agent = static_cast<double>(pool.bytes()) / 10000.0;
  EXPECT_GT(bytes_per_agent, 8.0);
  EXPECT_LT(bytes_per_agent, 11.0);  // 1024 / 127 = 8.06 per time, a quarter spare at most
  // Emptied and refilled: nothing new is allocated.
  const std::uint64_t before = pool.bytes();
  while (!q.empty()) q.pop_front(pool);
  for (int k = 0; k < 10000; ++k) q.push_back(k, pool);
  EXPECT_EQ(pool.bytes(), before);
}

TEST(PairQueues, OneQueuePerPairWithPositiveDelay) {
  Delays delays = Delays::matrix(Matrix::Zero(3, 3));
  delays.d(0, 1) = 1.0;
  delays.d(2, 0) = 0.5;
  const PairQueues queues(delays);
  EXPECT_EQ(queues.queues(), 2);
  EXPECT_EQ(queues.queue_of(0, 2), PairQueues::kNoQueue);  // d = 0: no transit
  EXPECT_EQ(queues.queue_of(1, 1), PairQueues::kNoQueue);
  const int q = queues.queue_of(2, 0);
  ASSERT_NE(q, PairQueues::kNoQueue);
  EXPECT_EQ(queues.from(q), 2);
  EXPECT_EQ(queues.to(q), 0);
  EXPECT_EQ(queues.delay(q), 0.5);
}

TEST(PairQueues, ArrivalsInTimeOrderWithTheScanOfFewPairs) {
  static_assert(6 <= EarliestFront::kScanLimit);
  testing::expect_arrivals_in_time_order<PairQueues>(3);  // 6 pairs: the scan
}

TEST(PairQueues, ArrivalsInTimeOrderWithTheHeapOfManyPairs) {
  static_assert(20 > EarliestFront::kScanLimit);
  testing::expect_arrivals_in_time_order<PairQueues>(5);  // 20 pairs: the tree
}

TEST(PairQueues, TiesLeaveInTheOrderOfOneSortedStore) {
  testing::expect_the_order_of_one_sorted_store<PairQueues>(3);  // the scan
  testing::expect_the_order_of_one_sorted_store<PairQueues>(5);  // the tree
}

TEST(PairQueues, CountsInTransitPerDestination) {
  PairQueues queues(Delays::abs_diff(3, 1.0));
  queues.depart(queues.queue_of(0, 2), 0.0);
  queues.depart(queues.queue_of(1, 2), 0.1);
  queues.depart(queues.queue_of(2, 0), 0.2);
  CountVector to;
  queues.in_transit_to(to);
  EXPECT_EQ(to, (CountVector(3) << 1, 0, 2).finished());
  EXPECT_EQ(queues.storage_bytes(), 4 * sizeof(TimeBlock));  // the pool's first chunk
}

#ifndef NDEBUG
// What the FIFOs rely on, checked in debug builds (the sanitizer builds run these): arrival
// times that never decrease per pair, and an arrival only when someone is in transit.
TEST(PairQueuesDeathTest, AssertTheirOrderAssumptions) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        PairQueues queues(Delays::abs_diff(3, 1.0));
        queues.depart(queues.queue_of(0, 1), 0.5);
        queues.depart(queues.queue_of(0, 1), 0.25);  // earlier than the one before
      },
      "arrival >= fifo.back");
  EXPECT_DEATH(
      {
        PairQueues queues(Delays::abs_diff(3, 1.0));
        queues.arrive();
      },
      "total_ > 0");
}
#endif

}  // namespace
}  // namespace popsim
