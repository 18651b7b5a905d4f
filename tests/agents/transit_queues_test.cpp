#include "popsim/agents/transit_queues.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <utility>
#include <vector>

#include "popsim/random/rng.hpp"

namespace popsim {
namespace {

TEST(ArrivalRing, KeepsFifoOrderAcrossGrowthAndWrapAround) {
  ArrivalRing ring;
  std::deque<double> expected;
  double next = 0.0;
  // Interleave pushes and pops so that the ring wraps before it grows several times.
  for (int round = 0; round < 200; ++round) {
    for (int k = 0; k < 3; ++k) {
      ring.push_back(next);
      expected.push_back(next);
      next += 1.0;
    }
    for (int k = 0; k < 2; ++k) {
      ASSERT_EQ(ring.front(), expected.front());
      ring.pop_front();
      expected.pop_front();
    }
  }
  EXPECT_EQ(ring.size(), expected.size());
  while (!expected.empty()) {
    ASSERT_EQ(ring.front(), expected.front());
    ring.pop_front();
    expected.pop_front();
  }
  EXPECT_TRUE(ring.empty());
  // 200 agents at the peak fit in 256 slots: growth by doubling, never more than 2x.
  EXPECT_EQ(ring.capacity(), 256u);
}

TEST(TransitQueues, OneQueuePerPairWithPositiveDelay) {
  Delays delays{Matrix::Zero(3, 3)};
  delays.d(0, 1) = 1.0;
  delays.d(2, 0) = 0.5;
  const TransitQueues queues(delays);
  EXPECT_EQ(queues.queues(), 2);
  EXPECT_EQ(queues.queue_of(0, 2), TransitQueues::kNoQueue);  // d = 0: no transit
  EXPECT_EQ(queues.queue_of(1, 1), TransitQueues::kNoQueue);
  const int q = queues.queue_of(2, 0);
  ASSERT_NE(q, TransitQueues::kNoQueue);
  EXPECT_EQ(queues.from(q), 2);
  EXPECT_EQ(queues.to(q), 0);
  EXPECT_EQ(queues.delay(q), 0.5);
}

TEST(TransitQueues, ArrivalsComeOutInTimeOrderAcrossPairs) {
  // Delays 0.7, 1.4, 2.1 between four strategies: departures on random pairs at increasing
  // times must come out sorted by arrival time, whatever pair they are on.
  TransitQueues queues(Delays::abs_diff(4, 0.7));
  ASSERT_EQ(queues.queues(), 12);
  Engine engine = stream(7, 0);
  std::vector<std::pair<double, int>> expected;
  double t = 0.0;
  for (int k = 0; k < 5000; ++k) {
    t += exponential1(engine) * 0.01;
    const int q = static_cast<int>(uniform01(engine) * 12.0);
    queues.depart(q, t);
    expected.emplace_back(t + queues.delay(q), q);
  }
  EXPECT_EQ(queues.total(), 5000);
  std::sort(expected.begin(), expected.end());
  for (const auto& [time, queue] : expected) {
    ASSERT_EQ(queues.next_time(), time);
    ASSERT_EQ(queues.arrive(), queue);
  }
  EXPECT_EQ(queues.total(), 0);
  EXPECT_TRUE(std::isinf(queues.next_time()));
}

TEST(TransitQueues, CountsInTransitPerDestination) {
  TransitQueues queues(Delays::abs_diff(3, 1.0));
  queues.depart(queues.queue_of(0, 2), 0.0);
  queues.depart(queues.queue_of(1, 2), 0.1);
  queues.depart(queues.queue_of(2, 0), 0.2);
  CountVector to;
  queues.in_transit_to(to);
  EXPECT_EQ(to, (CountVector(3) << 1, 0, 2).finished());
  EXPECT_EQ(queues.ring_bytes(), 3 * 16 * sizeof(double));  // three rings of 16 slots
}

}  // namespace
}  // namespace popsim
