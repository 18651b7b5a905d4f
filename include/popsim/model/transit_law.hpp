// The law of a transit time. A switch j -> i spends a random time in transit whose mean is the
// delay matrix's d_ji: the law is a family plus shape parameters, so a scenario's delay matrix
// keeps its meaning (the means) whatever the law. `fixed` (the default) is exactly d_ji, the
// paper's model. Sampling uses Boost.Random's distributions (stable across platforms, as
// core/random.hpp), the distribution functions Boost.Math's.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "popsim/core/error.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"

namespace popsim {

enum class TransitFamily {
  kFixed,
  kExponential,
  kErlang,
  kGamma,
  kUniform,
  kLognormal,
  kEmpirical
};

// The family's name in scenario files ("fixed", "erlang", ...), and back (nullopt: unknown).
const char* family_name(TransitFamily family);
std::optional<TransitFamily> family_named(const std::string& name);
inline constexpr const char* kTransitFamilyNames =
    "fixed, exponential, erlang, gamma, uniform, lognormal, empirical";

// An empirical law's shape, scaled to mean 1 (a pair's transit time is d_ji times a draw). From
// samples: the empirical distribution of the (rescaled) samples. From a histogram: uniform
// within each bin, with the bins' weights.
struct EmpiricalShape {
  std::string source;           // the file it was read from, for messages
  std::vector<double> points;   // samples (sorted), or the bin edges (increasing)
  std::vector<double> weights;  // histogram: each bin's probability; empty for samples

  // Samples (>= 0, not all 0) or a histogram (edges increasing from >= 0, weights >= 0 and not
  // all 0), rescaled to mean 1. Throws std::invalid_argument with what is wrong.
  static EmpiricalShape from_samples(std::vector<double> samples, std::string source);
  static EmpiricalShape from_histogram(std::vector<double> edges, std::vector<double> weights,
                                       std::string source);
  bool histogram() const { return !weights.empty(); }
  double cdf(double t) const;
  double quantile(double p) const;
  double sample(Engine& rng) const;
  double largest() const { return points.back(); }
  double cv() const;
};

struct TransitLaw {
  TransitFamily family = TransitFamily::kFixed;
  double shape = 1.0;   // erlang: k stages (a whole number >= 1); gamma: shape > 0
  double cv = 0.5;      // lognormal: coefficient of variation > 0
  double spread = 0.5;  // uniform on mean * [1 - spread, 1 + spread], 0 < spread <= 1
  std::shared_ptr<const EmpiricalShape> empirical;  // empirical only

  static TransitLaw fixed() { return {}; }
  static TransitLaw exponential();
  static TransitLaw erlang(int k);
  static TransitLaw gamma(double shape);
  static TransitLaw uniform(double spread);
  static TransitLaw lognormal(double cv);
  static TransitLaw of_shape(std::shared_ptr<const EmpiricalShape> shape);

  bool is_fixed() const { return family == TransitFamily::kFixed; }
  // Exponential and Erlang: a chain of `stages()` exponential stages (phase type).
  bool is_chain() const {
    return family == TransitFamily::kExponential || family == TransitFamily::kErlang;
  }
  int stages() const;
  // Support bounded above (fixed, uniform, empirical).
  bool bounded() const;
  double coefficient_of_variation() const;

  // For a positive mean: P(T <= t), the p-quantile, and one draw. A mean of 0 is no transit.
  double cdf(double mean, double t) const;
  double quantile(double mean, double p) const;
  double sample(double mean, Engine& rng) const;
  // "erlang(k = 4)", "lognormal(cv = 0.5)", ...: for check's text.
  std::string describe() const;
};

// An Erlang trip (exponential for one stage) drawn as `stages` unit exponentials times the
// stage mean: cheaper than the gamma sampler for few stages. Inline because the exact engine's
// calendar store draws one per departure; TransitLaw::sample draws the same way.
inline double sum_of_exponential_stages(int stages, double stage_mean, Engine& rng) {
  double sum = 0.0;
  for (int k = 0; k < stages; ++k) sum += exponential1(rng);
  return stage_mean * sum;
}

// What is wrong with a law's parameters, keyed `prefix` + "shape" (or "cv", "spread").
void check_transit_law(const TransitLaw& law, const std::string& prefix, Violations& out);

}  // namespace popsim
