#include "popsim/tuning/fixed_oracle.hpp"

#include <algorithm>
#include <cmath>

#include "popsim/tuning/meanfield_batch.hpp"

namespace popsim {
namespace {

constexpr int kGrid = 17;
constexpr int kGoldenSteps = 8;

struct Scored {
  double log_lambda;
  double score;  // the time to the neighbourhood; unreached: after every reached one
  PathMetrics metrics;
};

double score_of(const PathMetrics& m, Time horizon) {
  return m.reached ? m.t_reach : horizon * (2.0 + m.final_distance);
}

// The cases at these log rates, solved in parallel.
std::vector<Scored> solve_at(const BenchCase& c, const std::vector<double>& log_lambdas,
                             const BenchThresholds& thresholds,
                             const std::vector<Vector>& equilibria, int threads) {
  std::vector<BenchCase> cases;
  for (double u : log_lambdas) cases.push_back(with_fixed_rate(c, std::exp(u)));
  std::vector<MeanfieldRun> runs;
  for (const BenchCase& k : cases) runs.push_back({&k.problem, k.meanfield});
  std::vector<MeanfieldOutcome> solved = solve_meanfields(runs, threads);
  std::vector<Scored> out;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (solved[k].failure) std::rethrow_exception(solved[k].failure);
    const PathMetrics m = path_metrics(
        meanfield_bench_path(cases[k].problem, solved[k].result.path, equilibria), thresholds);
    out.push_back({log_lambdas[k], score_of(m, c.problem.time.horizon), m});
  }
  return out;
}

}  // namespace

BenchCase with_fixed_rate(BenchCase c, double lambda) {
  if (c.problem.shared_rate) {
    c.problem.shared_rate = FixedRateSpec{lambda};
    return c;
  }
  for (std::size_t p = 0; p < c.problem.populations.size(); ++p) {
    const bool scaled = c.oracle && p < c.oracle->rate_scale.size();
    c.problem.populations[p].rate =
        FixedRateSpec{lambda * (scaled ? c.oracle->rate_scale[p] : 1.0)};
  }
  return c;
}

OracleResult fixed_oracle(const BenchCase& c, const BenchThresholds& thresholds,
                          const std::vector<Vector>& equilibria, int threads) {
  const OracleSearch search = c.oracle.value_or(OracleSearch{});
  const double hi = std::log(search.lambda_max), lo = std::log(search.lambda_min);
  std::vector<double> grid;
  for (int k = 0; k < kGrid; ++k) grid.push_back(hi + (lo - hi) * k / (kGrid - 1));
  std::vector<Scored> tried = solve_at(c, grid, thresholds, equilibria, threads);
  const auto better = [](const Scored& a, const Scored& b) { return a.score < b.score; };
  const std::size_t at = static_cast<std::size_t>(
      std::min_element(tried.begin(), tried.end(), better) - tried.begin());
  Scored best = tried[at];
  // Golden-section search between the neighbours, two solves at a time.
  double a = grid[at == 0 ? 0 : at - 1], b = grid[std::min<std::size_t>(at + 1, kGrid - 1)];
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int step = 0; step < kGoldenSteps; ++step) {
    const double u = b - ratio * (b - a), v = a + ratio * (b - a);
    const std::vector<Scored> pair = solve_at(c, {u, v}, thresholds, equilibria, threads);
    tried.insert(tried.end(), pair.begin(), pair.end());
    for (const Scored& s : pair)
      if (better(s, best)) best = s;
    if (pair[0].score <= pair[1].score)
      b = v;
    else
      a = u;
  }
  return {std::exp(best.log_lambda), best.metrics, static_cast<int>(tried.size())};
}

}  // namespace popsim
