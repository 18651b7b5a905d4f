#include "popsim/control/predictor.hpp"

#include <utility>

#include "popsim/analysis/quantities.hpp"
#include "popsim/analysis/rate_control.hpp"

namespace popsim {
namespace {

// Thrown by the sample sink to end a prediction that can no longer win (the solver's loop has
// no other exit; nothing it owns outlives the throw).
struct StopPrediction {};

}  // namespace

MeanfieldPredictor::MeanfieldPredictor(Problem model, double step, double sample,
                                       std::vector<Vector> equilibria, Accuracy accuracy)
    : model_(std::move(model)),
      step_(step),
      sample_(sample),
      equilibria_(std::move(equilibria)),
      accuracy_(accuracy) {}

PredictedPath MeanfieldPredictor::predict(const Vector& x, const TransitHistory& before,
                                          double lambda, Time horizon, Watch watch,
                                          const void* context) const {
  Problem run = model_;
  Population& population = run.populations.front();
  population.rate = FixedRateSpec{lambda};
  population.x0 = x;  // the in-game state; those in transit come from `before`
  population.y0 = Vector();
  RateControl rates(run, {RatePolicy(FixedRate{lambda})});
  MeanfieldOptions options;
  options.horizon = horizon;
  options.step = step_;
  options.output_step = sample_;
  if (accuracy_ == Accuracy::kFast) {
    options.breakpoint_order = 1;
    options.locate_kinks = false;
  }
  PredictedPath path;
  auto record = [&](const MeanfieldSample& s) {
    path.t.push_back(s.t);
    path.distance.push_back(distance_to_nearest(measured_state(run, s.x), equilibria_));
    path.transit.push_back(s.y_to.sum());
    path.x_end = s.x;
    if (watch != nullptr && watch(path, context)) throw StopPrediction{};
  };
  try {
    integrate_meanfield(run, rates, options, record, &before);
  } catch (const StopPrediction&) {
    path.stopped = true;
  }
  return path;
}

}  // namespace popsim
