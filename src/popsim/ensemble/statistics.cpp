#include "popsim/ensemble/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "popsim/ensemble/thread_pool.hpp"

namespace popsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Neumaier's compensated sum, in the order given.
double compensated_sum(const std::vector<double>& values) {
  double sum = 0.0;
  double compensation = 0.0;
  for (double v : values) {
    const double t = sum + v;
    compensation += std::abs(sum) >= std::abs(v) ? (sum - t) + v : (v - t) + sum;
    sum = t;
  }
  return sum + compensation;
}

// Quantities of one row for every replicate: out[r * Q + q].
void row_quantities(const ReplicateStore& store, Index row, const QuantityContext& context,
                    std::size_t q, std::vector<double>& out) {
  const Index n = store.strategies();
  Trajectory slice(n, store.populations());
  slice.reserve(store.replicates());
  Vector x(n), y(n);
  for (int r = 0; r < store.replicates(); ++r) store.append_row_to(r, row, slice, x, y);
  out.resize(static_cast<std::size_t>(store.replicates()) * q);
  for (int r = 0; r < store.replicates(); ++r)
    trajectory_quantities_row(slice, r, context, out.data() + static_cast<std::size_t>(r) * q);
}

}  // namespace

double quantile_sorted(const std::vector<double>& sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const double below = std::floor(h);
  const auto lo = static_cast<std::size_t>(below);
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - below) * (sorted[lo + 1] - sorted[lo]);
}

std::vector<double> quantiles_by_selection(std::vector<double>& values,
                                           const std::vector<double>& ascending_p) {
  std::vector<double> result;
  auto from = values.begin();  // everything before is <= values[lo] of the previous p
  for (double p : ascending_p) {
    const double h = static_cast<double>(values.size() - 1) * p;
    const double below = std::floor(h);
    const auto lo = values.begin() + static_cast<std::ptrdiff_t>(below);
    std::nth_element(from, lo, values.end());
    if (lo + 1 == values.end()) {
      result.push_back(*lo);
    } else {
      // The next order statistic is the smallest of the elements after lo.
      const double next = *std::min_element(lo + 1, values.end());
      result.push_back(*lo + (h - below) * (next - *lo));
    }
    from = lo;
  }
  return result;
}

Summary summarize(std::vector<double>& values) {
  if (std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); }))
    return {kNaN, kNaN, kNaN, kNaN, kNaN};
  const double count = static_cast<double>(values.size());
  const double mean = compensated_sum(values) / count;
  double squares = 0.0;
  for (double v : values) squares += (v - mean) * (v - mean);
  const double sd = values.size() > 1 ? std::sqrt(squares / (count - 1.0)) : kNaN;
  const std::vector<double> q = quantiles_by_selection(values, {0.05, 0.5, 0.95});
  return {mean, sd, q[0], q[1], q[2]};
}

EnsembleStatistics ensemble_statistics(const ReplicateStore& store, const QuantityContext& context,
                                       int threads) {
  EnsembleStatistics result;
  result.times = store.times();
  result.quantities = trajectory_quantities(context, store.strategies());
  result.replicates = store.replicates();
  const std::size_t q = result.quantities.size();
  const auto replicates = static_cast<std::size_t>(store.replicates());
  result.cells.resize(static_cast<std::size_t>(store.rows()) * q);
  parallel_ranges(static_cast<std::size_t>(store.rows()), threads,
                  [&](std::size_t begin, std::size_t end) {
                    std::vector<double> all, column(replicates);
                    for (std::size_t row = begin; row != end; ++row) {
                      row_quantities(store, static_cast<Index>(row), context, q, all);
                      for (std::size_t k = 0; k < q; ++k) {
                        for (std::size_t r = 0; r < replicates; ++r) column[r] = all[r * q + k];
                        result.cells[row * q + k] = summarize(column);
                      }
                    }
                  });
  return result;
}

}  // namespace popsim
