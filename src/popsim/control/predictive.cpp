#include "popsim/control/predictive.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "model_error.hpp"
#include "popsim/analysis/quantities.hpp"
#include "popsim/core/error.hpp"

namespace popsim {
namespace {

constexpr int kGrid = 7;         // candidates spaced geometrically in [lambda_min, lambda_0]
constexpr int kGoldenSteps = 6;  // refinements between the best one's neighbours
constexpr double kMaxWaitPeriods = 64.0;
constexpr double kUnreached = 1e3;  // a path whose excess does not fall: this many horizons
constexpr double kInfinite = std::numeric_limits<double>::infinity();

double excess(const PredictedPath& path, std::size_t r, const PredictiveSettings& s) {
  return std::max(path.distance[r] / s.distance, path.transit[r] / s.transit);
}

// The time from which the path stays inside; negative when its last sample is outside.
double entry_time(const PredictedPath& path, const PredictiveSettings& s) {
  std::size_t first = path.t.size();
  while (first > 0 && excess(path, first - 1, s) <= 1.0) --first;
  if (first == path.t.size()) return -1.0;
  if (first == 0) return 0.0;
  const double e0 = excess(path, first - 1, s), e1 = excess(path, first, s);
  const double t0 = path.t[first - 1], t1 = path.t[first];
  return t0 + (e0 - 1.0) / (e0 - e1) * (t1 - t0);  // where e crosses 1, linearly
}

// Not inside at the horizon: the time e would take to reach 1 at its decay rate over the
// second half of the path.
double extrapolated_entry(const PredictedPath& path, const PredictiveSettings& s, Time horizon) {
  const std::size_t last = path.t.size() - 1, mid = last / 2;
  const double e_end = excess(path, last, s), e_mid = excess(path, mid, s);
  const double span = path.t[last] - path.t[mid];
  if (std::isfinite(e_end) && e_end < e_mid && span > 0.0) {
    const double rate = std::log(e_mid / e_end) / span;
    return std::min(path.t[last] + std::log(e_end) / rate, kUnreached * horizon);
  }
  if (!std::isfinite(e_end)) return kInfinite;
  return kUnreached * horizon * (1.0 + std::log(e_end));
}

double transit_integral(const PredictedPath& path, Time until) {
  double sum = 0.0;
  for (std::size_t r = 1; r < path.t.size() && path.t[r - 1] < until; ++r)
    sum += 0.5 * (path.transit[r] + path.transit[r - 1]) * (path.t[r] - path.t[r - 1]);
  return sum;
}

// The watcher: a path outside past the best cost so far cannot beat it.
struct Bound {
  const PredictiveSettings* settings;
  double best;
};

bool beyond_bound(const PredictedPath& path, const void* context) {
  const auto& bound = *static_cast<const Bound*>(context);
  const std::size_t r = path.t.size() - 1;
  return path.t[r] > bound.best && excess(path, r, *bound.settings) > 1.0;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

double predicted_cost(const PredictedPath& path, const PredictiveSettings& settings, Time horizon) {
  if (path.stopped || path.t.empty()) return kInfinite;
  double T = entry_time(path, settings);
  if (T < 0.0) T = extrapolated_entry(path, settings, horizon);
  if (!std::isfinite(T)) return kInfinite;
  return T + settings.transit_weight * transit_integral(path, T);
}

PredictiveRule::PredictiveRule(PredictiveSettings settings,
                               std::shared_ptr<const MeanfieldPredictor> model)
    : settings_(settings), model_(std::move(model)), wait_(settings.period) {}

std::unique_ptr<RateRule> PredictiveRule::clone() const {
  return std::make_unique<PredictiveRule>(*this);
}

double PredictiveRule::cost_of(const Vector& x, const TransitHistory& before, double lambda,
                               double bound) {
  ++work_.predictions;
  const Bound context{&settings_, bound};
  try {
    const PredictedPath path =
        model_->predict(x, before, lambda, settings_.horizon,
                        std::isfinite(bound) ? &beyond_bound : nullptr, &context);
    return predicted_cost(path, settings_, settings_.horizon);
  } catch (const RuntimeFailure&) {
    return kInfinite;  // the model's mean field left the state space at this rate
  }
}

PredictiveRule::Choice PredictiveRule::choose(const Vector& x, const TransitHistory& before,
                                              double current) {
  const double in_force = cost_of(x, before, current, kInfinite);
  Choice best{current, in_force};
  if (best.cost == 0.0) return best;  // inside over the whole horizon: nothing to gain
  // A candidate's cost (the rate in force is not predicted twice). The grid's predictions stop
  // once beyond the best so far (a stopped one cannot win: +infinity); the golden-section
  // search's predictions run to the end, since it compares its two points even when neither
  // wins.
  auto evaluate = [&](double log_lambda, double bound) {
    const double lambda = std::exp(log_lambda);
    const double cost = lambda == current ? in_force : cost_of(x, before, lambda, bound);
    if (cost < best.cost) best = {lambda, cost};
    return cost;
  };
  const double hi = std::log(settings_.lambda0), lo = std::log(settings_.lambda_min);
  std::vector<double> grid(kGrid), cost(kGrid);
  for (int k = 0; k < kGrid; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    grid[uk] = hi + (lo - hi) * k / (kGrid - 1);
    cost[uk] = evaluate(grid[uk], best.cost);
  }
  const auto at =
      static_cast<std::size_t>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  if (!std::isfinite(cost[at])) return best;
  // Golden-section search in log lambda between the best grid point's neighbours.
  double a = grid[at == 0 ? 0 : at - 1], b = grid[std::min<std::size_t>(at + 1, kGrid - 1)];
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = evaluate(c, kInfinite), fd = evaluate(d, kInfinite);
  for (int step = 2; step < kGoldenSteps; ++step) {
    if (fc <= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - ratio * (b - a);
      fc = evaluate(c, kInfinite);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + ratio * (b - a);
      fd = evaluate(d, kInfinite);
    }
  }
  return best;
}

bool PredictiveRule::observe(const Observation& obs, double& lambda) {
  if (!reached(obs.t, next_)) return false;
  const auto start = std::chrono::steady_clock::now();
  if (obs.transit_view != nullptr)
    obs.transit_view->history(model_->model().populations.front().delays.max(), before_);
  else
    before_ = TransitHistory{};  // an engine without a view: nothing known in transit
  const Choice choice = choose(obs.x, before_, lambda);
  ++work_.decisions;
  // Settled (the rate in force keeps the population inside over the whole horizon): look
  // again less and less often.
  wait_ = choice.cost == 0.0 && choice.lambda == lambda
              ? std::min(2.0 * wait_, kMaxWaitPeriods * settings_.period)
              : settings_.period;
  next_ = obs.t + wait_;
  work_.seconds += seconds_since(start);
  if (choice.lambda == lambda) return false;
  lambda = choice.lambda;
  return true;
}

std::unique_ptr<RateRule> make_predictive_rule(const Problem& problem, int population) {
  const Population& governed = problem.populations[static_cast<std::size_t>(population)];
  const auto& spec = std::get<PredictiveSpec>(governed.rate);
  Problem model = believed_problem(problem, spec);
  const double d_max = model.populations.front().delays.max();
  PredictiveSettings s;
  s.lambda0 = spec.lambda;
  s.lambda_min = spec.lambda_min;
  s.period = spec.period ? *spec.period : 2.0 * d_max;
  s.horizon = spec.horizon ? *spec.horizon : std::max(50.0 * d_max, 20.0 * s.period);
  s.distance = spec.distance;
  s.transit = spec.transit;
  s.transit_weight = spec.transit_weight;
  if (!(s.period > 0.0))
    throw InputError(InputLocation{"", 0, "rate.period"}, "is required when no delay is positive");
  // The samples the cost reads: about 200 over the horizon, on the step grid.
  const double step = std::min(spec.step, s.period);
  const double sample = step * std::max(1.0, std::round(s.horizon / 200.0 / step));
  std::vector<Vector> equilibria = problem_equilibria(model);
  auto predictor = std::make_shared<const MeanfieldPredictor>(
      std::move(model), step, sample, std::move(equilibria), MeanfieldPredictor::Accuracy::kFast);
  return std::make_unique<PredictiveRule>(s, std::move(predictor));
}

}  // namespace popsim
