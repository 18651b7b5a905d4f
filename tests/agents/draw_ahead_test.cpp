// The exact engines of fixed size with fixed delays (three strategies; two populations of three,
// six) draw each switch's exponential and uniform ahead (ExactEngine::advance_drawn_ahead). They
// must produce the same events, bit for bit, as the engine's general loop, which draws them at
// the switch: the same dynamic-size engine (Size = -1) runs that loop on the same game from the
// same seed. Checked after every event,
// with agents in transit at t = 0 whose arrival times come from the engine's stream (so the
// first pair must be drawn after them), checkpoints with resyncs, a change of lambda, a move
// that joins at once and a forbidden one (null revisions). At the end the draw-ahead stream
// must stand exactly one exponential and one uniform further on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "../paper_scenarios.hpp"
#include "popsim/agents/detail/exact_engine.hpp"
#include "popsim/agents/simulate.hpp"

namespace popsim {
namespace {

using testing::paper_fig1;

// The general loop without the thinning against a bound (which the engine of any n takes for
// Smith on a linear game: another random path, the same law).
template <int Size>
using SmithEngine = ExactEngine<LinearPayoffs, Smith::Kernel, Size, FixedDelayStore<Size>, false>;

// The agents put in transit at t = 0 on the move 0 -> 2, arrival times drawn from the engine's
// stream after its construction, as simulate_exact does.
constexpr Count kInTransit = 50;

// Puts the agents in transit at t = 0 on the move 0 -> 2, arrival times drawn from the
// engine's stream after its construction, as simulate_exact does.
template <class E>
void start_on_the_road(E& engine, Engine& rng) {
  std::vector<double> arrivals(static_cast<std::size_t>(kInTransit));
  for (double& t : arrivals) t = 2.0 * uniform01(rng);
  std::sort(arrivals.begin(), arrivals.end());
  engine.start_in_transit(0, 2, arrivals);
}

template <int Size>
SmithEngine<Size> make_engine(const Scenario& s, Engine& rng) {
  const auto& game = std::get<LinearGame>(s.game.model());
  const auto& smith = std::get<Smith>(s.populations[0].protocol.model());
  SmithEngine<Size> engine(LinearPayoffs(game, s.agents.N + kInTransit), Smith::Kernel(smith, 3),
                           s.populations[0].delays, initial_counts(s.populations[0].x0, s.agents.N),
                           1.0, rng);
  start_on_the_road(engine, rng);
  return engine;
}

// Two classes of fig1's players sharing its game (masses 1/2), the rates of each class in its
// block of three (the engine with_exact_engine runs for them has Size = 6).
template <int Size>
using ClassesEngine = ExactEngine<LinearPayoffs, UniformBlockRates<Smith::Kernel, 3>, Size>;

template <int Size>
ClassesEngine<Size> make_classes_engine(const Scenario& s, Engine& rng) {
  const Layout layout = s.layout();
  const auto& smith = std::get<Smith>(s.populations[0].protocol.model());
  std::vector<Smith::Kernel> kernels(2, Smith::Kernel(smith, 3));
  ClassesEngine<Size> engine(
      LinearPayoffs(std::get<LinearGame>(flat_game(s).model()), s.agents.N + kInTransit),
      UniformBlockRates<Smith::Kernel, 3>(layout, std::move(kernels), {1.0, 0.7}), flat_delays(s),
      initial_population_counts(s, s.agents.N), 1.0, rng);
  start_on_the_road(engine, rng);
  return engine;
}

// Steps both engines (the draw-ahead one, of fixed size, and the loop, Size = -1, built alike
// from generators in the same state) to `horizon` through checkpoints every 0.05 (resync at
// each, lambda 0.4 from t = 2) and compares them after every event; returns the events seen.
template <class Ahead, class Loop>
std::uint64_t expect_same_events(Ahead& ahead, Loop& loop, Engine& rng_ahead, Engine& rng_loop,
                                 Time horizon) {
  std::uint64_t events = 0;
  for (int k = 1; 0.05 * k <= horizon; ++k) {
    const Time limit = 0.05 * k;
    for (;;) {
      const AgentEvent a = ahead.advance(limit);
      const AgentEvent b = loop.advance(limit);
      EXPECT_EQ(a, b);
      EXPECT_EQ(ahead.time(), loop.time());  // bit for bit
      EXPECT_EQ(ahead.counts(), loop.counts());
      EXPECT_EQ(ahead.in_transit(), loop.in_transit());
      if (a != b || ahead.time() != loop.time() || ahead.counts() != loop.counts())
        return events;  // one report, not one per remaining event
      if (a == AgentEvent::kNone) break;
      ++events;
      if (a == AgentEvent::kSwitch) {
        EXPECT_EQ(ahead.last_from(), loop.last_from());
        EXPECT_EQ(ahead.last_to(), loop.last_to());
      }
    }
    ahead.resync();
    loop.resync();
    EXPECT_EQ(ahead.payoffs(), loop.payoffs());
    EXPECT_EQ(ahead.switch_rate(), loop.switch_rate());
    if (limit == 2.0) {
      ahead.set_lambda(0.4);
      loop.set_lambda(0.4);
    }
  }
  EXPECT_EQ(ahead.switches(), loop.switches());
  EXPECT_EQ(ahead.arrivals(), loop.arrivals());
  // The pair drawn for the switch that never came, in the order the loop would draw it.
  exponential1(rng_loop);
  uniform01(rng_loop);
  EXPECT_TRUE(rng_ahead == rng_loop);
  return events;
}

// The three-strategy engine against the loop on scenario s.
std::uint64_t expect_same_events(const Scenario& s, std::uint64_t seed, Time horizon) {
  Engine rng_ahead = stream(seed, 0), rng_loop = stream(seed, 0);
  SmithEngine<3> ahead = make_engine<3>(s, rng_ahead);
  SmithEngine<-1> loop = make_engine<-1>(s, rng_loop);
  return expect_same_events(ahead, loop, rng_ahead, rng_loop, horizon);
}

TEST(DrawAhead, SameEventsAsTheLoopThatDrawsAtTheSwitch) {
  const std::uint64_t events = expect_same_events(paper_fig1(20000), 5, 8.0);
  EXPECT_GT(events, 10000u);  // switches and arrivals in both directions
}

TEST(DrawAhead, SameEventsWithAMoveThatJoinsAtOnce) {
  Scenario s = paper_fig1(20000);
  s.populations[0].delays.d(0, 1) = 0.0;
  s.populations[0].delays.d(2, 1) = 0.3;
  EXPECT_GT(expect_same_events(s, 6, 8.0), 10000u);
}

TEST(DrawAhead, SameEventsWithForbiddenMoves) {
  Scenario s = paper_fig1(20000);
  s.populations[0].delays.forbid(1, 2);  // revisions choosing 1 -> 2 are null
  EXPECT_GT(expect_same_events(s, 7, 8.0), 10000u);
}

TEST(DrawAhead, TwoPopulationsOfThreeSameEventsAsTheLoop) {
  Scenario s = testing::classes_sharing(paper_fig1(20000), 2);
  s.populations[1].delays.d(2, 1) = 0.0;  // class 2's move 2 -> 1 joins at once
  s.populations[1].delays.forbid(0, 1);   // and its revisions choosing 0 -> 1 are null
  Engine rng_ahead = stream(8, 0), rng_loop = stream(8, 0);
  ClassesEngine<6> ahead = make_classes_engine<6>(s, rng_ahead);
  ClassesEngine<-1> loop = make_classes_engine<-1>(s, rng_loop);
  EXPECT_GT(expect_same_events(ahead, loop, rng_ahead, rng_loop, 8.0), 10000u);
}

}  // namespace
}  // namespace popsim
