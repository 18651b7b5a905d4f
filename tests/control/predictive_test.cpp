// The predictive rate policy (control/predictive.hpp) on cases whose answer is known
// independently: the fastest fixed rate of a two-strategy game with one delay, computed by
// hand, and the mean field continued from a state and its transit history against the run it
// was taken from.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "popsim/agents/detail/delay_queues.hpp"
#include "popsim/agents/detail/pair_queues.hpp"
#include "popsim/agents/detail/queue_transit_view.hpp"
#include "popsim/analysis/quantities.hpp"
#include "popsim/analysis/rate_policy.hpp"
#include "popsim/control/install.hpp"
#include "popsim/control/predictive.hpp"
#include "popsim/control/predictor.hpp"
#include "popsim/meanfield/solver.hpp"

namespace popsim {
namespace {

// Two strategies, F(x) = -a x (crowding: each strategy pays less the more play it), Smith with
// rho, one delay d both ways. With z = x_1 - x_2 and the signed flux g = f_12 - f_21 =
// lambda rho a x_1 z ~ k z (x_1 ~ 1/2, k = lambda rho a / 2), z' = -g(t) - g(t - d): the linear
// delay equation z' = -k z(t) - k z(t - d). Its rightmost root s(k) is lowest where it is a
// double real root: s = -k (1 + e^{-sd}) and 1 = k d e^{-sd} give ln(kd) + kd + 1 = 0, so
// k* d = W(1/e) = 0.2784645..., s* = -(1 + W(1/e)) / d. The fastest fixed rate (for a small
// neighbourhood, where the asymptotic decay rate decides) is lambda* = 2 W(1/e) / (rho a d).
constexpr double kW1e = 0.278464542761074;  // Lambert W(1/e)
constexpr double kA = 1.0, kRho = 1.0, kD = 1.0;

Problem crowding_game(const RateSpec& rate) {
  Problem problem;
  problem.game = Game::matrix(-kA * Matrix::Identity(2, 2), Vector::Zero(2));
  Population& p = problem.populations.front();
  Smith smith;
  smith.rho = kRho;
  p.protocol = Protocol(smith);
  p.delays = Delays::uniform(2, kD);
  p.x0 = Vector(2);
  p.x0 << 0.6, 0.4;
  p.rate = rate;
  problem.time.horizon = 40.0;
  problem.time.output_step = 0.01;
  return problem;
}

// Distance 1e-6 (small: the decay rate decides), transit 0.5 (never binding).
PredictiveSpec crowding_spec() {
  PredictiveSpec spec;
  spec.lambda = 2.0;
  spec.lambda_min = 0.05;
  spec.horizon = 40.0;
  spec.distance = 1e-6;
  spec.transit = 0.5;
  spec.step = 0.01;
  return spec;
}

// The first time from which the fixed-rate mean field stays within `distance` (in-game, to
// (1/2, 1/2)), interpolated between output rows like the policy's cost.
double entry_time_at(double lambda, double distance) {
  const Problem problem = crowding_game(FixedRateSpec{lambda});
  const MeanfieldResult run = solve_meanfield(problem, MeanfieldSpec{.step = 0.01});
  const std::vector<Vector> eq = problem_equilibria(problem);
  Index first = run.path.rows();
  const auto dist = [&](Index r) {
    return distance_to_nearest(measured_state(problem, run.path.x(r)), eq);
  };
  while (first > 0 && dist(first - 1) <= distance) --first;
  if (first == run.path.rows() || first == 0) return run.path.time(first == 0 ? 0 : first - 1);
  const double e0 = dist(first - 1) / distance, e1 = dist(first) / distance;
  return run.path.time(first - 1) +
         (e0 - 1.0) / (e0 - e1) * (run.path.time(first) - run.path.time(first - 1));
}

TEST(Predictive, PicksTheFastestFixedRateOfTheDelayEquation) {
  const double hand = 2.0 * kW1e / (kRho * kA * kD);  // 0.5569
  // The best fixed rate in hindsight by brute force: entry times on a grid of 1% steps.
  double best_lambda = 0.0, best_time = 1e300;
  for (double lambda = 0.3; lambda < 1.0; lambda *= 1.01) {
    const double t = entry_time_at(lambda, 1e-6);
    if (t < best_time) best_time = t, best_lambda = lambda;
  }
  // The hand value is asymptotic (an infinitely small neighbourhood; the double root's
  // t e^{st} transient and the nonlinearity shift the finite optimum): within 10%.
  EXPECT_NEAR(best_lambda / hand, 1.0, 0.10) << "brute force " << best_lambda;
  const Problem problem = crowding_game(crowding_spec());
  auto rule = make_predictive_rule(problem, 0);
  auto& predictive = dynamic_cast<PredictiveRule&>(*rule);
  const PredictiveRule::Choice choice =
      predictive.choose(problem.populations.front().x0, TransitHistory{}, 2.0);
  // The search's resolution: 6 golden-section steps leave a bracket of 0.08 in log lambda.
  EXPECT_NEAR(choice.lambda / best_lambda, 1.0, 0.05) << "policy " << choice.lambda;
  EXPECT_NEAR(choice.lambda / hand, 1.0, 0.10);
  // Its predicted cost is the entry time of the fixed rate it picked (the policy predicts
  // without landing on kinks and breakpoints: within 0.05 of 9-10 time units).
  EXPECT_NEAR(choice.cost, entry_time_at(choice.lambda, 1e-6), 0.05);
  std::cout << "hand " << hand << ", brute force " << best_lambda << " (entry " << best_time
            << "), policy " << choice.lambda << " (predicted entry " << choice.cost << ")\n";
}

TEST(Predictive, ChoiceCostIsThatOfItsOwnPrediction) {
  const Problem problem = crowding_game(crowding_spec());
  auto rule = make_predictive_rule(problem, 0);
  auto& predictive = dynamic_cast<PredictiveRule&>(*rule);
  const Vector& x0 = problem.populations.front().x0;
  const PredictiveRule::Choice choice = predictive.choose(x0, TransitHistory{}, 2.0);
  const PredictiveSettings& s = predictive.settings();
  const PredictedPath path =
      predictive.model().predict(x0, TransitHistory{}, choice.lambda, s.horizon);
  EXPECT_EQ(predicted_cost(path, s, s.horizon), choice.cost);
}

// A rule that keeps its rate and, at its first look at or after `at`, keeps the state and the
// engine's transit history.
struct Capture {
  Time at = 10.0;
  std::optional<Time> t;
  Vector x;
  TransitHistory before;
};

class CapturingRule final : public RateRule {
 public:
  CapturingRule(double lambda, Capture* capture) : lambda_(lambda), capture_(capture) {}
  double initial_lambda() const override { return lambda_; }
  bool observe(const Observation& obs, double& /*lambda*/) override {
    if (!capture_->t && reached(obs.t, capture_->at)) {
      capture_->t = obs.t;
      capture_->x = obs.x;
      EXPECT_NE(obs.transit_view, nullptr);
      obs.transit_view->history(2.0, capture_->before);
    }
    return false;
  }
  std::unique_ptr<RateRule> clone() const override {
    return std::make_unique<CapturingRule>(*this);
  }
  std::string kind() const override { return "capturing"; }

 private:
  double lambda_;
  Capture* capture_;
};

TEST(Predictive, PredictionEqualsTheRunItContinues) {
  // The paper's game (RPS a = 1, b = 2, rho = 1/4, d_ji = |i - j|) at lambda = 0.5, from
  // x0 = (0.6, 0.3, 0.1): the run to t = 30, and the prediction from its state and transit
  // history at t = 10 over 20 time units, both with steps of 0.01.
  Problem problem;
  Population& p = problem.populations.front();
  p.x0 = Vector(3);
  p.x0 << 0.6, 0.3, 0.1;
  PredictiveSpec spec;
  spec.lambda = 0.5;
  p.rate = spec;
  problem.time.horizon = 30.0;
  problem.time.output_step = 0.01;
  Capture capture;
  install_rate_rule_factory("predictive", [&capture](const Problem&, int) {
    return std::make_unique<CapturingRule>(0.5, &capture);
  });
  const MeanfieldResult run = solve_meanfield(problem, MeanfieldSpec{.step = 0.01});
  install_control_policies();  // the real rule again, for the other tests
  ASSERT_TRUE(capture.t.has_value());
  EXPECT_NEAR(*capture.t, 10.0, 1e-9);
  ASSERT_GT(capture.before.intervals(), 0);
  double in_transit = 0.0;
  for (const Matrix& m : capture.before.mass) in_transit += m.sum();
  EXPECT_GT(in_transit, 0.01);  // departures older than their delay are counted too

  const std::vector<Vector> eq = problem_equilibria(problem);
  const MeanfieldPredictor predictor(problem, 0.01, 0.01, eq);
  const PredictedPath predicted = predictor.predict(capture.x, capture.before, 0.5, 20.0);
  ASSERT_EQ(predicted.t.size(), 2001u);
  double worst_distance = 0.0, worst_transit = 0.0;
  for (std::size_t k = 0; k < predicted.t.size(); ++k) {
    const Index row = 1000 + static_cast<Index>(k);
    ASSERT_NEAR(run.path.time(row), 10.0 + predicted.t[k], 1e-9);
    const double distance = distance_to_nearest(measured_state(problem, run.path.x(row)), eq);
    worst_distance = std::max(worst_distance, std::abs(distance - predicted.distance[k]));
    worst_transit = std::max(worst_transit, std::abs(run.path.y(row).sum() - predicted.transit[k]));
  }
  // The continuation takes the same steps from the same history; it only misses the
  // breakpoints the run had scheduled before t = 10 (delayed echoes of earlier kinks), where
  // RK4 at h = 0.01 errs by far less than 1e-7 over 20 time units.
  EXPECT_LT(worst_distance, 1e-7);
  EXPECT_LT(worst_transit, 1e-7);
  // The policy's own predictions skip the kinks and higher breakpoints (MeanfieldPredictor::
  // Accuracy::kFast): first order where the protocol has a kink, so about h = 0.01 times the
  // flux's jump in slope; 1e-4 is what a decision at thresholds of 1e-2 and 1e-3 can take.
  const MeanfieldPredictor fast(problem, 0.01, 0.01, eq, MeanfieldPredictor::Accuracy::kFast);
  const PredictedPath quick = fast.predict(capture.x, capture.before, 0.5, 20.0);
  ASSERT_EQ(quick.t.size(), predicted.t.size());
  double worst_fast = 0.0;
  for (std::size_t k = 0; k < quick.t.size(); ++k)
    worst_fast = std::max({worst_fast, std::abs(quick.distance[k] - predicted.distance[k]),
                           std::abs(quick.transit[k] - predicted.transit[k])});
  EXPECT_LT(worst_fast, 1e-4);
  std::cout << "continuation: distance " << worst_distance << ", transit " << worst_transit
            << "; fast " << worst_fast << "\n";
}

// Either fixed-delay store (FIFOs per pair, per delay) as the policy sees it.
template <class Queues>
void expect_transit_view_bins_every_agent() {
  // Three strategies, d = |i - j|: departures at t = 0.05 (0 -> 1, arrives 1.05), 0.95
  // (0 -> 2, arrives 2.95) and 1.5 (2 -> 1, arrives 2.5), seen at t = 1.7 by 10 agents.
  Queues queues(Delays::abs_diff(3, 1.0));
  queues.depart(queues.queue_of(0, 1), 0.05);
  queues.depart(queues.queue_of(0, 2), 0.95);
  queues.depart(queues.queue_of(2, 1), 1.5);
  queues.arrive();  // the first arrives at 1.05, before the look
  const QueueTransitView view(queues, 3, 10.0, 1.7);
  TransitHistory h;
  view.history(2.0, h);
  ASSERT_EQ(h.intervals(), 20);
  EXPECT_DOUBLE_EQ(h.edges.front(), -2.0);
  EXPECT_DOUBLE_EQ(h.edges.back(), 0.0);
  // 0.95 - 1.7 = -0.75: interval [-0.8, -0.7], index 12; 1.5 - 1.7 = -0.2: index 18.
  EXPECT_DOUBLE_EQ(h.mass[12](0, 2), 0.1);
  EXPECT_DOUBLE_EQ(h.mass[18](2, 1), 0.1);
  EXPECT_NEAR(h.start[12](0, 2), 1.0, 1e-12);  // 0.1 over 0.1 time units
  double total = 0.0;
  for (const Matrix& m : h.mass) total += m.sum();
  EXPECT_DOUBLE_EQ(total, 0.2);
}

TEST(Predictive, AgentsTransitViewBinsEveryAgentInTransit) {
  expect_transit_view_bins_every_agent<PairQueues>();
  expect_transit_view_bins_every_agent<DelayQueues>();
}

}  // namespace
}  // namespace popsim
