// The [rate] section of a scenario as plain data: which policy tunes lambda and its parameters
// (docs/scenario.md, "Rate policies"). make_rate_policy() turns it into a RatePolicy.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace popsim {

struct RateSpec {
  // "fixed" | "algorithm1" | "algorithm1-measured" | "step-down" | "transit-target" |
  // "schedule" | "table"
  std::string policy = "fixed";
  double lambda = 1.0;  // fixed: the rate; every other policy: lambda_0 (table: its first row)

  // algorithm1 and algorithm1-measured
  double delta = 0.25;      // 0 < delta < 1/2
  std::optional<double> M;  // algorithm1: overrides of the paper's constants
  std::optional<double> B;
  // algorithm1-measured: M = safety * running max of |y'| / lambda^2, measured over windows of
  // `window` time units (default d_max) while lambda has been constant for at least d_max.
  double safety = 2.0;  // >= 1
  std::optional<double> window;

  // step-down: every `period` (default 2 d_max), unless S-bar fell to at most `factor` times its
  // value at the previous check, lambda *= gamma (never below lambda_min).
  double gamma = 0.5;    // 0 < gamma < 1
  double factor = 0.95;  // 0 < factor < 1
  std::optional<double> period;
  double lambda_min = 0.0;  // step-down, transit-target: >= 0, < lambda

  // transit-target: target(t) = target / (1 + t / target_tau)^target_power; at most every
  // `period` (default d_max): transit > target(t) -> lambda *= gamma; transit < target(t) / 2
  // -> lambda = min(lambda * up, lambda_0).
  double target = 0.01;  // 0 < target < 1
  double target_tau = 100.0;
  double target_power = 1.0;
  double up = 1.1;  // >= 1

  // schedule: lambda(t) = lambda_0 / (1 + t / tau)^power, applied whenever it has moved by more
  // than the relative `resolution` from the rate in force.
  double tau = 10.0;
  double power = 1.0;
  double resolution = 0.01;  // 0 < resolution < 1

  // table: [[t_0 = 0, lambda_0], [t_1, lambda_1], ...], times increasing, rates > 0.
  std::vector<std::pair<double, double>> table;
};

}  // namespace popsim
