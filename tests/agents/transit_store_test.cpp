// Which store the exact engine keeps its travellers in (transit_store_for, the one place that
// chooses), and that the calendar's store (RandomTransit) draws its exponential and Erlang
// trips exactly as TransitLaw::sample does: the same times from the same engine.
#include "popsim/agents/detail/transit_store.hpp"

#include <gtest/gtest.h>

#include "../paper_scenarios.hpp"
#include "popsim/agents/detail/random_transit.hpp"
#include "popsim/core/random.hpp"

namespace popsim {
namespace {

TransitStore store_with(const TransitLaw& law, const TransitLaw* pair_law = nullptr) {
  Scenario s = testing::paper_scenario(1.0, 5.0);
  s.populations[0].delays.law = law;
  if (pair_law != nullptr) s.populations[0].delays.pair_laws.push_back({0, 2, *pair_law});
  return transit_store_for(s, flat_delays(s));
}

TEST(TransitStore, FixedDelaysKeepTheFifosExponentialOnesTheStagesTheRestTheCalendar) {
  EXPECT_EQ(store_with(TransitLaw::fixed()), TransitStore::kPairQueues);
  EXPECT_EQ(store_with(TransitLaw::exponential()), TransitStore::kStages);
  // Erlang trips: k store events per trip in stages, one push and pop in the calendar.
  EXPECT_EQ(store_with(TransitLaw::erlang(2)), TransitStore::kCalendar);
  EXPECT_EQ(store_with(TransitLaw::erlang(4)), TransitStore::kCalendar);
  const TransitLaw erlang = TransitLaw::erlang(4);
  EXPECT_EQ(store_with(TransitLaw::exponential(), &erlang), TransitStore::kCalendar);
  EXPECT_EQ(store_with(TransitLaw::lognormal(0.5)), TransitStore::kCalendar);
  EXPECT_EQ(store_with(TransitLaw::uniform(0.5)), TransitStore::kCalendar);
  const TransitLaw fixed = TransitLaw::fixed();
  EXPECT_EQ(store_with(TransitLaw::exponential(), &fixed), TransitStore::kCalendar)
      << "a fixed pair among random ones draws d_ji in the calendar";
}

TEST(TransitStore, FixedDelaysKeepFifosPerPairOnlyForThreeStrategiesOfOnePopulation) {
  Scenario s = testing::paper_scenario(1.0, 5.0);
  ASSERT_EQ(transit_store_for(s, flat_delays(s)), TransitStore::kPairQueues);
  Scenario four = s;  // n = 4: the engine of any size, FIFOs per distinct delay
  four.game = Game::matrix(Matrix::Identity(4, 4), Vector::Zero(4));
  four.populations[0].delays = Delays::abs_diff(4, 1.0);
  four.populations[0].x0 = Vector::Constant(4, 0.25);
  four.populations[0].y0 = Vector::Zero(4);
  EXPECT_EQ(transit_store_for(four, flat_delays(four)), TransitStore::kDelayQueues);
  // two classes of three sharing the game (the Size == 6 engine): per delay
  const Scenario two = testing::classes_sharing(s, 2);
  EXPECT_EQ(transit_store_for(two, flat_delays(two)), TransitStore::kDelayQueues);
}

TEST(TransitStore, TravellersArrivingAtGivenTimesTakeTheCalendar) {
  Scenario s = testing::paper_scenario(1.0, 5.0);
  s.populations[0].delays.law = TransitLaw::exponential();
  s.populations[0].x0 = Eigen::Vector3d(0.5, 0.25, 0.1);
  s.populations[0].y0 = Eigen::Vector3d(0.05, 0.05, 0.05);
  EXPECT_EQ(transit_store_for(s, flat_delays(s)), TransitStore::kStages);
  s.populations[0].y_arrival = Eigen::Vector3d(1.5, 0.5, 1.0);
  EXPECT_EQ(transit_store_for(s, flat_delays(s)), TransitStore::kCalendar);
}

TEST(TransitStore, TheCalendarDrawsChainsAsTransitLawSample) {
  // Departures at t = 0 on one pair: the arrivals, in order, are the sorted draws of
  // TransitLaw::sample from an engine in the same state.
  for (const TransitLaw& law : {TransitLaw::exponential(), TransitLaw::erlang(4),
                                TransitLaw::erlang(40), TransitLaw::lognormal(0.5)}) {
    Delays delays = Delays::abs_diff(3, 1.0);
    delays.law = law;
    Engine store_rng = stream(3, 0), law_rng = stream(3, 0);
    RandomTransit store(delays, store_rng);
    const int queue = store.queue_of(0, 2);  // mean 2
    std::vector<double> expected;
    for (int k = 0; k < 500; ++k) {
      store.depart(queue, 0.0);
      expected.push_back(law.sample(2.0, law_rng));
    }
    std::sort(expected.begin(), expected.end());
    for (double t : expected) {
      ASSERT_EQ(store.next_time(), t) << law.describe();
      EXPECT_EQ(store.arrive(), queue);
    }
    EXPECT_EQ(store.total(), 0);
  }
}

}  // namespace
}  // namespace popsim
