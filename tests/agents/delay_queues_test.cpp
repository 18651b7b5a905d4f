#include "popsim/agents/detail/delay_queues.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "fixed_delay_store_checks.hpp"
#include "popsim/core/random.hpp"

namespace popsim {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

TEST(ArrivalQueue, KeepsFifoOrderAcrossBlocks) {
  ArrivalBlockPool pool;
  ArrivalQueue a, b;
  std::deque<std::pair<double, int>> expected_a, expected_b;
  double next = 0.0;
  // Two queues interleaved on one pool, growing by one per round, so that blocks are taken,
  // handed back and reused by the other queue.
  for (int round = 0; round < 2000; ++round) {
    for (int k = 0; k < 3; ++k) {
      ArrivalQueue& q = k == 1 ? b : a;
      auto& e = k == 1 ? expected_b : expected_a;
      q.push(next, round % 7, pool);
      e.emplace_back(next, round % 7);
      next += 1.0;
    }
    ASSERT_EQ(a.front_time(), expected_a.front().first);
    ASSERT_EQ(a.front_queue(), expected_a.front().second);
    a.pop_front(pool);
    expected_a.pop_front();
    if (round % 3 == 0) {
      ASSERT_EQ(b.front_time(), expected_b.front().first);
      b.pop_front(pool);
      expected_b.pop_front();
    }
  }
  EXPECT_EQ(a.size(), expected_a.size());
  EXPECT_EQ(b.size(), expected_b.size());
  for (auto* fifo : {&a, &b}) {
    auto& e = fifo == &a ? expected_a : expected_b;
    while (!e.empty()) {
      ASSERT_EQ(fifo->front_time(), e.front().first);
      ASSERT_EQ(fifo->front_queue(), e.front().second);
      fifo->pop_front(pool);
      e.pop_front();
    }
    EXPECT_TRUE(fifo->empty());
  }
}

TEST(ArrivalQueue, MemoryFollowsThePeakOccupancy) {
  // 100 000 arrivals through one queue, at most 10 000 held at once: the pool holds about
  // 10 000 * 12 bytes (plus its last chunk), not 100 000.
  ArrivalBlockPool pool;
  ArrivalQueue q;
  for (int k = 0; k < 100000; ++k) {
    q.push(k, 3, pool);
    if (k >= 10000) q.pop_front(pool);
  }
  const double bytes_per_agent = static_cast<double>(pool.bytes()) / 10000.0;
  EXPECT_GT(bytes_per_agent, 12.0);
  EXPECT_LT(bytes_per_agent, 16.5);  // 1024 / 84 = 12.2 per arrival, a quarter spare at most
  // Emptied and refilled: nothing new is allocated.
  const std::uint64_t before = pool.bytes();
  while (!q.empty()) q.pop_front(pool);
  for (int k = 0; k < 10000; ++k) q.push(k, 3, pool);
  EXPECT_EQ(pool.bytes(), before);
}

TEST(ArrivalQueue, ATieInTimeGoesBeforeTheHigherQueues) {
  // 200 arrivals at time 1 on queues 300, 299, ..., 101 (across three blocks, the head part
  // read out on the way), then one on queue 50 at time 1 and 2: (time, queue) order.
  ArrivalBlockPool pool;
  ArrivalQueue q;
  EXPECT_TRUE(q.push(0.5, 7, pool));  // the front: the queue was empty
  EXPECT_FALSE(q.push(1.0, 300, pool));
  q.pop_front(pool);  // the head moves into the tied run's block
  for (int k = 299; k > 100; --k) EXPECT_TRUE(q.push(1.0, k, pool)) << k;  // each goes first
  q.pop_front(pool);  // queue 101 leaves; the tied run starts after the head now
  EXPECT_FALSE(q.push(1.0, 250, pool));
  EXPECT_TRUE(q.push(1.0, 50, pool));
  EXPECT_FALSE(q.push(2.0, 1, pool));
  std::vector<int> order;
  q.for_each([&](double t, int queue) {
    if (t == 1.0) order.push_back(queue);
  });
  std::vector<int> expected{50};
  for (int k = 102; k <= 300; ++k) {
    expected.push_back(k);
    if (k == 250) expected.push_back(250);
  }
  EXPECT_EQ(order, expected);
  for (const int queue : expected) {
    ASSERT_EQ(q.front_time(), 1.0);
    ASSERT_EQ(q.front_queue(), queue);
    q.pop_front(pool);
  }
  EXPECT_EQ(q.front_time(), 2.0);
  EXPECT_EQ(q.size(), 1u);
}

TEST(DelayQueues, OneQueuePerPairWithPositiveDelay) {
  Delays delays = Delays::matrix(Matrix::Zero(3, 3));
  delays.d(0, 1) = 1.0;
  delays.d(2, 0) = 0.5;
  delays.d(1, 2) = 1.0;
  const DelayQueues queues(delays);
  EXPECT_EQ(queues.queues(), 3);
  EXPECT_EQ(DelayQueues::delay_groups(delays), 2);          // 1 and 0.5
  EXPECT_EQ(queues.queue_of(0, 2), DelayQueues::kNoQueue);  // d = 0: no transit
  EXPECT_EQ(queues.queue_of(1, 1), DelayQueues::kNoQueue);
  const int q = queues.queue_of(2, 0);
  ASSERT_NE(q, DelayQueues::kNoQueue);
  EXPECT_EQ(queues.from(q), 2);
  EXPECT_EQ(queues.to(q), 0);
  EXPECT_EQ(queues.delay(q), 0.5);
  EXPECT_EQ(DelayQueues::delay_groups(Delays::abs_diff(30, 0.1)), 29);
}

TEST(DelayQueues, ArrivalsInTimeOrderWithTheScanOfFewDelays) {
  testing::expect_arrivals_in_time_order<DelayQueues>(
      3);  // 2 delays and the slot of t = 0: the scan
}

TEST(DelayQueues, ArrivalsInTimeOrderWithTheHeapOfManyDelays) {
  static_assert(12 > EarliestFront::kScanLimit);
  testing::expect_arrivals_in_time_order<DelayQueues>(
      12);  // 11 delays and the slot of t = 0: the tree
}

TEST(DelayQueues, TiesLeaveInTheOrderOfOneSortedStore) {
  testing::expect_the_order_of_one_sorted_store<DelayQueues>(3);   // the scan
  testing::expect_the_order_of_one_sorted_store<DelayQueues>(12);  // the tree
}

TEST(EarliestFront, SameOrderInBothModes) {
  // Equal times on different slots, inserted out of order: both modes pop by (time, key).
  for (const int slots : {4, 12}) {
    EarliestFront front(slots);
    front.insert(3, 2.0, 30);
    front.insert(1, 2.0, 10);
    front.insert(2, 1.0, 40);
    EXPECT_EQ(front.slot(), 2);
    front.advance_top(kNever, 0);
    EXPECT_EQ(front.slot(), 1);
    EXPECT_EQ(front.key(), 10);
    EXPECT_EQ(front.time(), 2.0);
    front.advance_top(5.0, 5);
    EXPECT_EQ(front.slot(), 3);
    front.advance_earlier(1, 2.0, 20);  // slot 1 moves ahead of slot 3 (key 30)
    EXPECT_EQ(front.slot(), 1);
    front.advance_top(kNever, 0);
    EXPECT_EQ(front.slot(), 3);
    front.advance_earlier(3, 2.0, 29);  // the top slot itself
    EXPECT_EQ(front.key(), 29);
    front.advance_top(kNever, 0);
    EXPECT_TRUE(std::isinf(front.time()));
  }
}

TEST(DelayQueues, CountsInTransitPerDestination) {
  DelayQueues queues(Delays::abs_diff(3, 1.0));
  queues.depart(queues.queue_of(0, 2), 0.0);
  queues.depart(queues.queue_of(1, 2), 0.1);
  queues.depart(queues.queue_of(2, 0), 0.2);
  queues.arrive_at(queues.queue_of(2, 1), 0.05);
  CountVector to;
  queues.in_transit_to(to);
  EXPECT_EQ(to, (CountVector(3) << 1, 1, 2).finished());
  EXPECT_EQ(queues.storage_bytes(), 4 * sizeof(ArrivalBlock));  // the pool's first chunk
  EXPECT_EQ(queues.arrive(), queues.queue_of(2, 1));  // the one on the road at t = 0, at 0.05
  queues.in_transit_to(to);
  EXPECT_EQ(to, (CountVector(3) << 1, 0, 2).finished());
  EXPECT_EQ(queues.arrive(), queues.queue_of(1, 2));  // at 0.1 + 1, before 0 -> 2 at 0 + 2
  EXPECT_EQ(queues.arrive(), queues.queue_of(0, 2));
}

TEST(DelayQueues, MemoryOfTheMemoryEstimate) {
  // What memory_estimate assumes: 1024 / 84 bytes per agent in transit, at most two partly used
  // blocks per non-empty FIFO (one per distinct delay, one per pair for those on the road at
  // t = 0), a quarter spare for the pool's growth. 12 strategies, delays |i - j| / 4: 11 delays,
  // 132 pairs; 60 000 agents on the road at t = 0 (in pair order, as start_in_transit puts them),
  // then 60 000 departures over one time unit, none arrived yet.
  const Delays delays = Delays::abs_diff(12, 0.25);
  DelayQueues queues(delays);
  const int pairs = queues.queues();
  Engine engine = stream(3, 0);
  for (int q = 0; q < pairs; ++q) {
    std::vector<double> times(60000 / static_cast<std::size_t>(pairs) + 1);
    for (double& t : times) t = uniform01(engine) * queues.delay(q);
    std::sort(times.begin(), times.end());
    for (double t : times) queues.arrive_at(q, t);
  }
  for (int k = 0; k < 60000; ++k)
    queues.depart(static_cast<int>(uniform01(engine) * pairs), 0.25 + k / 60000.0 * 0.01);
  const double agents = static_cast<double>(queues.total());
  const double fifos = DelayQueues::delay_groups(delays) + pairs;
  const double bytes = static_cast<double>(queues.storage_bytes());
  EXPECT_GE(bytes, agents * 12.0);
  EXPECT_LE(bytes, 1.25 * (agents * 1024.0 / kArrivalsPerBlock + 2.0 * fifos * 1024.0));
}

#ifndef NDEBUG
// What the FIFOs rely on, checked in debug builds (the sanitizer builds run these): arrival
// times that never decrease per delay, and an arrival only when someone is in transit.
TEST(DelayQueuesDeathTest, AssertTheirOrderAssumptions) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        DelayQueues queues(Delays::abs_diff(3, 1.0));
        queues.depart(queues.queue_of(0, 1), 0.5);
        queues.depart(queues.queue_of(1, 2), 0.25);  // the same delay, earlier than before
      },
      "time >= last_time_");
  EXPECT_DEATH(
      {
        DelayQueues queues(Delays::abs_diff(3, 1.0));
        queues.arrive_at(queues.queue_of(0, 1), 0.5);
        queues.arrive_at(queues.queue_of(0, 1), 0.25);  // one pair's, out of order
      },
      "arrival >= fifo.back_time");
  EXPECT_DEATH(
      {
        DelayQueues queues(Delays::abs_diff(3, 1.0));
        queues.arrive();
      },
      "total_ > 0");
}
#endif

}  // namespace
}  // namespace popsim
