#include "popsim/model/rate/rate_spec.hpp"

#include <fmt/format.h>

#include <type_traits>

#include "popsim/core/parameters.hpp"

namespace popsim {
namespace {

void check_lambda_min(double lambda, double lambda_min, const std::string& prefix,
                      Violations& out) {
  if (!(lambda_min >= 0.0 && lambda_min < lambda))
    out.push_back(
        {prefix + ".lambda_min",
         fmt::format("must satisfy 0 <= lambda_min < lambda ({}), got {}", lambda, lambda_min)});
}

void check_table(const std::vector<std::pair<double, double>>& rows, const std::string& prefix,
                 Violations& out) {
  const auto fail = [&](const std::string& what) { out.push_back({prefix + ".table", what}); };
  if (rows.empty())
    return fail(
        "is required for policy = \"table\": [[0, lambda_0], [t_1, "
        "lambda_1], ...]");
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto [t, lambda] = rows[r];
    if (r == 0 && t != 0.0) return fail(fmt::format("must start at t = 0, starts at {}", t));
    if (r > 0 && !(t > rows[r - 1].first))
      return fail(fmt::format("times must increase, row {} has t = {}", r + 1, t));
    if (!(lambda > 0.0))
      return fail(fmt::format("rates must be > 0, row {} has lambda = {}", r + 1, lambda));
  }
}

}  // namespace

double initial_lambda(const RateSpec& rate) {
  return std::visit(
      [](const auto& spec) {
        if constexpr (std::is_same_v<std::decay_t<decltype(spec)>, RateTableSpec>)
          return spec.table.empty() ? 0.0 : spec.table.front().second;
        else
          return spec.lambda;
      },
      rate);
}

RateSpec scaled_rates(RateSpec rate, double factor) {
  std::visit(
      [factor](auto& spec) {
        using Spec = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<Spec, RateTableSpec>) {
          for (auto& row : spec.table) row.second *= factor;
        } else {
          spec.lambda *= factor;
          if constexpr (std::is_same_v<Spec, StepDownSpec> ||
                        std::is_same_v<Spec, TransitTargetSpec> ||
                        std::is_same_v<Spec, PredictiveSpec>)
            spec.lambda_min *= factor;
        }
      },
      rate);
  return rate;
}

void check_rate_spec(const RateSpec& rate, const std::string& prefix, Violations& out) {
  std::visit([&](const auto& spec) { check_ranges(spec, prefix, out); }, rate);
  if (const auto* s = std::get_if<StepDownSpec>(&rate))
    check_lambda_min(s->lambda, s->lambda_min, prefix, out);
  if (const auto* s = std::get_if<TransitTargetSpec>(&rate))
    check_lambda_min(s->lambda, s->lambda_min, prefix, out);
  if (const auto* s = std::get_if<RateTableSpec>(&rate)) check_table(s->table, prefix, out);
  if (const auto* s = std::get_if<PredictiveSpec>(&rate)) {
    check_lambda_min(s->lambda, s->lambda_min, prefix, out);
    if (s->period && s->horizon && !(*s->horizon >= *s->period))
      out.push_back({prefix + ".horizon", fmt::format("must be at least {}.period ({}), got {}",
                                                      prefix, *s->period, *s->horizon)});
  }
}

}  // namespace popsim
