// The mean field continued from an observed state: the in-game shares x and the departures
// still in transit (model/rate/observation.hpp, TransitHistory), at one fixed rate, over a
// horizon. What the predictive policy (predictive.hpp) compares its candidate rates with, and
// what the tests compare with an independent mean-field run.
#pragma once

#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/model/problem.hpp"
#include "popsim/model/rate/observation.hpp"

namespace popsim {

// A predicted path on its sample grid (t relative to the start of the prediction).
struct PredictedPath {
  std::vector<Time> t;
  std::vector<double> distance;  // to the nearest of the model's equilibria
  std::vector<double> transit;   // share in transit
  Vector x_end;                  // in-game shares at the last sample
  bool stopped = false;          // the watcher ended it early
};

class MeanfieldPredictor {
 public:
  // How closely a prediction follows the solver's own runs. kExact: as solve_meanfield (steps
  // on the breakpoints of order 3 and on the protocol's kinks). kFast, what the policy uses:
  // steps on the grid, breakpoints of order 1 only, kinks not located. On a game with many
  // distinct delays (matrix10: 45) the breakpoints of order 3 and the kinks' echoes are most of
  // a run's steps; a decision needs the path to the accuracy of its thresholds, not to 1e-8.
  enum class Accuracy { kExact, kFast };

  // `model`: one population (its rate spec is ignored); `step`: the mean-field step;
  // `sample`: the grid of the path's samples; `equilibria` of the model.
  MeanfieldPredictor(Problem model, double step, double sample, std::vector<Vector> equilibria,
                     Accuracy accuracy = Accuracy::kExact);

  // Called after every sample with the path so far; true stops the prediction there.
  using Watch = bool (*)(const PredictedPath& path, const void* context);

  PredictedPath predict(const Vector& x, const TransitHistory& before, double lambda, Time horizon,
                        Watch watch = nullptr, const void* context = nullptr) const;

  const Problem& model() const { return model_; }
  const std::vector<Vector>& equilibria() const { return equilibria_; }
  double sample() const { return sample_; }

 private:
  Problem model_;
  double step_;
  double sample_;
  std::vector<Vector> equilibria_;
  Accuracy accuracy_;
};

}  // namespace popsim
