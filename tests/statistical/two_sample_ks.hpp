// The two-sample Kolmogorov-Smirnov test the same-law tests share.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace popsim::testing {

// Two-sample KS statistic sup |F_a - F_b|, evaluated after every distinct value (ties handled).
inline double ks_statistic(std::vector<double> a, std::vector<double> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::size_t i = 0, j = 0;
  double d = 0.0;
  while (i < a.size() && j < b.size()) {
    const double v = std::min(a[i], b[j]);
    while (i < a.size() && a[i] == v) ++i;
    while (j < b.size() && b[j] == v) ++j;
    d = std::max(d, std::abs(static_cast<double>(i) / static_cast<double>(a.size()) -
                             static_cast<double>(j) / static_cast<double>(b.size())));
  }
  return d;
}

// Asymptotic p-value of the statistic: the Kolmogorov tail Q(z) with Stephens' correction, by
// the series that converges fast on each side of z = 1.18 (as in Numerical Recipes' qks).
inline double ks_p_value(double d, std::size_t na, std::size_t nb) {
  const double ne =
      static_cast<double>(na) * static_cast<double>(nb) / static_cast<double>(na + nb);
  const double z = (std::sqrt(ne) + 0.12 + 0.11 / std::sqrt(ne)) * d;
  if (z <= 0.0) return 1.0;
  const double pi = 3.14159265358979323846;
  if (z < 1.18) {
    const double y = std::exp(-pi * pi / (8.0 * z * z));
    const double cdf =
        std::sqrt(2.0 * pi) / z * (y + std::pow(y, 9) + std::pow(y, 25) + std::pow(y, 49));
    return std::clamp(1.0 - cdf, 0.0, 1.0);
  }
  const double x = std::exp(-2.0 * z * z);
  return std::clamp(2.0 * (x - std::pow(x, 4) + std::pow(x, 9)), 0.0, 1.0);
}

// Expects a[q] and b[q] to have the same law for every quantity q: KS tests at family level
// 1e-3 (Bonferroni over the quantities), skipping a quantity that is one constant in both
// samples (lambda under a fixed rate). `label(q)` names a failure. Returns the smallest p-value.
inline double expect_same_laws(const std::vector<std::vector<double>>& a,
                               const std::vector<std::vector<double>>& b,
                               const std::function<std::string(std::size_t)>& label) {
  const double level = 1e-3 / static_cast<double>(a.size());
  double smallest = 1.0;
  for (std::size_t q = 0; q < a.size(); ++q) {
    const bool constant =
        std::all_of(a[q].begin(), a[q].end(), [&](double v) { return v == a[q][0]; }) &&
        a[q] == b[q];
    if (constant) continue;
    const double p = ks_p_value(ks_statistic(a[q], b[q]), a[q].size(), b[q].size());
    smallest = std::min(smallest, p);
    EXPECT_GT(p, level) << label(q);
  }
  return smallest;
}

}  // namespace popsim::testing
