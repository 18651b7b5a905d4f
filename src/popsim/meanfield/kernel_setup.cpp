#include <algorithm>
#include <cmath>
#include <limits>

#include "popsim/meanfield/detail/kernel.hpp"

namespace popsim::meanfield_detail {
namespace {

void add_sums(const std::vector<double>& delays, std::size_t first, int terms, double partial,
              std::vector<double>& out) {
  if (terms == 0) {
    out.push_back(partial);
    return;
  }
  for (std::size_t k = first; k < delays.size(); ++k)
    add_sums(delays, k, terms - 1, partial + delays[k], out);
}

// Sorted, with values equal to rounding error merged.
void sort_unique(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(),
                      [](double a, double b) { return std::abs(a - b) <= 1e-13 * (1.0 + b); }),
          v.end());
}

}  // namespace

Tolerances tolerances(const MeanfieldOptions& options, double max_delay) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const double scale = std::max(1.0, options.horizon + max_delay);
  Tolerances tol{};
  // Times of order `scale` carry rounding of a few ulps; breakpoints computed as sums t + d
  // differ by that much from the same time reached another way.
  tol.merge = std::max(1e-10 * options.step, 64.0 * eps * scale);
  // At least the merge tolerance (twice): a step end merged onto a grid point still reads the
  // history at the boundary it was meant to.
  tol.snap = 2.0 * tol.merge;
  // Landing within this of a kink leaves a local error of order slope_jump * tol^2 (< 1e-17
  // at the default step); it is also the least progress a step redone at a kink makes.
  tol.kink = std::max(1e-6 * options.step, 100.0 * tol.merge);
  return tol;
}

std::vector<double> delay_sums(const std::vector<double>& delays, int min_terms, int max_terms) {
  std::vector<double> out;
  for (int terms = min_terms; terms <= max_terms; ++terms) add_sums(delays, 0, terms, 0.0, out);
  sort_unique(out);
  return out;
}

KernelSetup::KernelSetup(std::vector<SwitchingFunction> switches_, const Delays& delays,
                         Layout layout_, const MeanfieldOptions& options)
    : pairs(delays, TransitPlan{options.step, options.chain_trick}),
      layout(std::move(layout_)),
      tol(tolerances(options, delays.max())),
      switches(std::move(switches_)) {
  for (Index k = 0; k < pairs.size(); ++k)
    pair_population.push_back(layout.population_of(pairs[k].from));
  const int order = options.breakpoint_order;
  const std::vector<double>& all = pairs.distinct_delays();
  // A jump of the flux (t = 0, a rate change) makes x' jump one delay later, x'' two, ...
  jump_offsets = delay_sums(all, 1, order);
  // A kink (slope jump of the affected pairs' fluxes) is a jump of x'' at t*, which makes every
  // flux's second derivative jump: x''' jumps at t* + d for every delay d. The affected pairs'
  // own kinks arrive one of their delays later (x'' jumps again), then echo further.
  const std::vector<double> generic = delay_sums(all, 1, order - 2);
  const std::vector<double> further = delay_sums(all, 0, order - 2);
  for (const SwitchingFunction& f : switches) {
    uses_average = uses_average || f.down < 0;
    std::vector<double> offsets = generic;
    if (order >= 2)
      for (Index k : affected_pairs(f, pairs))
        if (pairs[k].group >= 0)  // random delays smooth the echoes out
          for (double s : further) offsets.push_back(pairs[k].delay + s);
    sort_unique(offsets);
    kink_offsets.push_back(std::move(offsets));
  }
}

}  // namespace popsim::meanfield_detail
