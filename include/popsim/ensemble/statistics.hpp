// Per output time and quantity: mean, sd, q05, q50, q95 over the replicates.
//
// Definitions (R values v_0..v_{R-1}):
//   mean  sum in replicate index order (Neumaier-compensated) divided by R;
//   sd    sample standard deviation, sqrt(sum (v - mean)^2 / (R - 1)), two-pass; NaN (written
//         as an empty field) when R = 1: the spread of one value is undefined, not zero;
//   q_p   exact quantile, Hyndman & Fan type 7 (R's default, numpy's "linear"): with the
//         values sorted, h = (R - 1) p, q_p = v_(floor h) + (h - floor h)(v_(floor h + 1) -
//         v_(floor h)).
// A quantity that is undefined (NaN) in any replicate is undefined in the ensemble: all five
// numbers are NaN and are written as empty fields.
#pragma once

#include <string>
#include <vector>

#include "popsim/analysis/quantities.hpp"
#include "popsim/core/types.hpp"
#include "popsim/ensemble/replicate_store.hpp"

namespace popsim {

struct Summary {
  double mean, sd, q05, q50, q95;
};

// Type-7 quantile of values sorted ascending (non-empty), 0 <= p <= 1: the definition.
double quantile_sorted(const std::vector<double>& sorted, double p);
// The same numbers for several ascending p without sorting (std::nth_element, O(R) each):
// what summarize() uses. Reorders `values` (non-empty).
std::vector<double> quantiles_by_selection(std::vector<double>& values,
                                           const std::vector<double>& ascending_p);

// The summary of `values` (non-empty), in the order given; reorders `values`.
Summary summarize(std::vector<double>& values);

struct EnsembleStatistics {
  std::vector<Time> times;
  std::vector<std::string> quantities;  // trajectory_quantities(n)
  std::vector<Summary> cells;           // [row][quantity]
  int replicates = 0;

  const Summary& at(Index row, Index quantity) const {
    return cells[static_cast<std::size_t>(row) * quantities.size() +
                 static_cast<std::size_t>(quantity)];
  }
};

// The statistics of a complete store; rows are reduced in parallel on `threads` threads, each
// row on its own, so the result does not depend on the thread count. Extra memory: one R x Q
// buffer per thread.
EnsembleStatistics ensemble_statistics(const ReplicateStore& store, const QuantityContext& context,
                                       int threads);

}  // namespace popsim
