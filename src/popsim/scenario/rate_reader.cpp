#include "rate_reader.hpp"

#include <fmt/format.h>

#include <cmath>

#include "popsim/analysis/algorithm1_constants.hpp"
#include "popsim/core/error.hpp"

namespace popsim::detail {
namespace {

constexpr const char* kPolicies =
    "fixed, algorithm1, algorithm1-measured, step-down, transit-target, schedule, table";

void require(bool ok, TomlSection& s, const std::string& key, const std::string& what) {
  if (!ok) s.fail(key, what);
}

// A number in the open interval (lo, hi).
double between(TomlSection& s, const std::string& key, double fallback, double lo, double hi) {
  const double v = s.number(key, fallback);
  require(v > lo && v < hi, s, key,
          fmt::format("must satisfy {} < {} < {}, got {}", lo, key, hi, v));
  return v;
}

double positive(TomlSection& s, const std::string& key, double fallback) {
  const double v = s.number(key, fallback);
  require(v > 0.0, s, key, fmt::format("must be > 0, got {}", v));
  return v;
}

std::optional<double> optional_positive(TomlSection& s, const std::string& key) {
  const auto v = s.optional_number(key);
  require(!v || *v > 0.0, s, key, fmt::format("must be > 0, got {}", v ? *v : 0.0));
  return v;
}

void read_lambda_min(TomlSection& s, RateSpec& rate) {
  rate.lambda_min = s.number("lambda_min", 0.0);
  require(rate.lambda_min >= 0.0 && rate.lambda_min < rate.lambda, s, "lambda_min",
          fmt::format("must satisfy 0 <= lambda_min < lambda ({}), got {}", rate.lambda,
                      rate.lambda_min));
}

void read_algorithm1(TomlSection& s, RateSpec& rate, bool measured) {
  rate.delta = s.number("delta", 0.25);
  require(rate.delta > 0.0 && rate.delta < 0.5, s, "delta",
          fmt::format("must satisfy 0 < delta < 1/2, got {}", rate.delta));
  rate.B = optional_positive(s, "B");
  if (!measured) {
    rate.M = optional_positive(s, "M");
    s.reject_unread("policy, lambda, delta, M, B");
    return;
  }
  rate.safety = s.number("safety", 2.0);
  require(rate.safety >= 1.0, s, "safety", fmt::format("must be >= 1, got {}", rate.safety));
  rate.window = optional_positive(s, "window");
  s.reject_unread("policy, lambda, delta, B, safety, window");
}

void read_step_down(TomlSection& s, RateSpec& rate) {
  rate.gamma = between(s, "gamma", 0.5, 0.0, 1.0);
  rate.factor = between(s, "factor", 0.95, 0.0, 1.0);
  rate.period = optional_positive(s, "period");
  read_lambda_min(s, rate);
  s.reject_unread("policy, lambda, gamma, factor, period, lambda_min");
}

void read_transit_target(TomlSection& s, RateSpec& rate) {
  rate.target = between(s, "target", 0.01, 0.0, 1.0);
  rate.target_tau = positive(s, "target_tau", 100.0);
  rate.target_power = s.number("target_power", 1.0);
  require(rate.target_power >= 0.0, s, "target_power",
          fmt::format("must be >= 0, got {}", rate.target_power));
  rate.gamma = between(s, "gamma", 0.5, 0.0, 1.0);
  rate.up = s.number("up", 1.1);
  require(rate.up >= 1.0, s, "up", fmt::format("must be >= 1, got {}", rate.up));
  rate.period = optional_positive(s, "period");
  read_lambda_min(s, rate);
  s.reject_unread(
      "policy, lambda, target, target_tau, target_power, gamma, up, period, lambda_min");
}

void read_schedule(TomlSection& s, RateSpec& rate) {
  rate.tau = positive(s, "tau", 10.0);
  rate.power = positive(s, "power", 1.0);
  rate.resolution = between(s, "resolution", 0.01, 0.0, 1.0);
  s.reject_unread("policy, lambda, tau, power, resolution");
}

void read_table(TomlSection& s, RateSpec& rate) {
  const auto rows = s.matrix("table");
  if (!rows)
    s.fail("table", "is required for policy = \"table\": [[0, lambda_0], [t_1, lambda_1], ...]");
  require(rows->cols() == 2, s, "table", "rows must be [t, lambda] pairs");
  for (Index r = 0; r < rows->rows(); ++r) {
    const double t = (*rows)(r, 0), lambda = (*rows)(r, 1);
    require(r > 0 || t == 0.0, s, "table", fmt::format("must start at t = 0, starts at {}", t));
    require(r == 0 || t > (*rows)(r - 1, 0), s, "table",
            fmt::format("times must increase, row {} has t = {}", r + 1, t));
    require(lambda > 0.0, s, "table",
            fmt::format("rates must be > 0, row {} has lambda = {}", r + 1, lambda));
    rate.table.emplace_back(t, lambda);
  }
  rate.lambda = rate.table.front().second;
  s.reject_unread("policy, table");
}

}  // namespace

RateSpec read_rate_section(TomlSection s) {
  RateSpec rate;
  rate.policy = s.string("policy", "fixed");
  if (rate.policy == "table") {
    read_table(s, rate);
    return rate;
  }
  rate.lambda = positive(s, "lambda", 1.0);
  if (rate.policy == "fixed")
    s.reject_unread("policy, lambda");
  else if (rate.policy == "algorithm1" || rate.policy == "algorithm1-measured")
    read_algorithm1(s, rate, rate.policy == "algorithm1-measured");
  else if (rate.policy == "step-down")
    read_step_down(s, rate);
  else if (rate.policy == "transit-target")
    read_transit_target(s, rate);
  else if (rate.policy == "schedule")
    read_schedule(s, rate);
  else
    s.fail("policy", fmt::format("unknown policy '{}' (allowed: {})", rate.policy, kPolicies));
  return rate;
}

void check_rate_consistency(const Scenario& sc, TomlSection& rate) {
  const bool paper = sc.rate.policy == "algorithm1";
  if ((paper || sc.rate.policy == "algorithm1-measured") && !sc.protocol.is_smith())
    rate.fail("policy", fmt::format("{} needs protocol.kind = \"smith\" (its storage function is "
                                    "Smith's)",
                                    sc.rate.policy));
  if (paper && !sc.rate.M) {
    const double M =
        algorithm1_M(sc.strategies(), sc.protocol.scale(), jacobian_bound(sc.game), sc.delays);
    require(std::isfinite(M), rate, "M",
            "the paper's constant M overflows for this game, rho and delays; give rate.M");
  }
  const bool no_delays = !(sc.delays.max() > 0.0);
  if (no_delays && sc.rate.policy == "algorithm1-measured" && !sc.rate.window)
    rate.fail("window", "is required when no delay is positive (its default is d_max)");
  if (no_delays && (sc.rate.policy == "step-down" || sc.rate.policy == "transit-target") &&
      !sc.rate.period)
    rate.fail("period",
              "is required when no delay is positive (its default is a multiple of d_max)");
}

}  // namespace popsim::detail
