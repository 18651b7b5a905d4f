#include "popsim/model/transit_law.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/distributions/gamma.hpp>
#include <boost/math/distributions/lognormal.hpp>
#include <boost/random/gamma_distribution.hpp>
#include <boost/random/lognormal_distribution.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace popsim {
namespace {

constexpr double kMaxParameter = 1e6;  // shapes beyond this are a fixed delay in all but cost

struct Named {
  TransitFamily family;
  const char* name;
};
constexpr Named kFamilies[] = {
    {TransitFamily::kFixed, "fixed"},         {TransitFamily::kExponential, "exponential"},
    {TransitFamily::kErlang, "erlang"},       {TransitFamily::kGamma, "gamma"},
    {TransitFamily::kUniform, "uniform"},     {TransitFamily::kLognormal, "lognormal"},
    {TransitFamily::kEmpirical, "empirical"},
};

// The lognormal law of mean `mean` and coefficient of variation cv: log T ~ N(mu, sigma^2).
boost::math::lognormal_distribution<double> lognormal_of(double mean, double cv) {
  const double s2 = std::log1p(cv * cv);
  return {std::log(mean) - 0.5 * s2, std::sqrt(s2)};
}

// The gamma shape of a chain or gamma law (exponential: 1).
double gamma_shape(const TransitLaw& law) {
  return law.family == TransitFamily::kExponential ? 1.0 : law.shape;
}

void rescale_to_mean_one(std::vector<double>& points, double mean, const std::string& source) {
  if (!(mean > 0.0) || !std::isfinite(mean))
    throw std::invalid_argument(source + ": the times have mean 0; a law needs a positive mean");
  for (double& p : points) p /= mean;
}

}  // namespace

const char* family_name(TransitFamily family) {
  for (const Named& f : kFamilies)
    if (f.family == family) return f.name;
  return "?";
}

std::optional<TransitFamily> family_named(const std::string& name) {
  for (const Named& f : kFamilies)
    if (name == f.name) return f.family;
  return std::nullopt;
}

EmpiricalShape EmpiricalShape::from_samples(std::vector<double> samples, std::string source) {
  if (samples.empty()) throw std::invalid_argument(source + ": no samples (the file has no rows)");
  for (double s : samples)
    if (!(s >= 0.0) || !std::isfinite(s))
      throw std::invalid_argument(
          fmt::format("{}: samples must be finite and >= 0, got {}", source, s));
  std::sort(samples.begin(), samples.end());
  const double mean =
      std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
  rescale_to_mean_one(samples, mean, source);
  return EmpiricalShape{std::move(source), std::move(samples), {}};
}

EmpiricalShape EmpiricalShape::from_histogram(std::vector<double> edges,
                                              std::vector<double> weights, std::string source) {
  if (weights.empty()) throw std::invalid_argument(source + ": no bins (the file has no rows)");
  if (edges.size() != weights.size() + 1)
    throw std::invalid_argument(source + ": a histogram needs one more edge than bins");
  double total = 0.0, mean = 0.0;
  for (std::size_t b = 0; b < weights.size(); ++b) {
    if (!(edges[b] >= 0.0) || !std::isfinite(edges[b + 1]) || !(edges[b + 1] > edges[b]))
      throw std::invalid_argument(
          fmt::format("{}: bin {} is [{}, {}]; bins must be finite, >= 0 and increasing", source,
                      b + 1, edges[b], edges[b + 1]));
    if (!(weights[b] >= 0.0) || !std::isfinite(weights[b]))
      throw std::invalid_argument(fmt::format(
          "{}: bin {} has weight {}; weights must be finite and >= 0", source, b + 1, weights[b]));
    total += weights[b];
    mean += weights[b] * 0.5 * (edges[b] + edges[b + 1]);
  }
  if (!(total > 0.0)) throw std::invalid_argument(source + ": the bins' weights are all 0");
  for (double& w : weights) w /= total;
  rescale_to_mean_one(edges, mean / total, source);
  return EmpiricalShape{std::move(source), std::move(edges), std::move(weights)};
}

double EmpiricalShape::cdf(double t) const {
  if (!histogram()) {
    const auto below = std::upper_bound(points.begin(), points.end(), t) - points.begin();
    return static_cast<double>(below) / static_cast<double>(points.size());
  }
  double sum = 0.0;
  for (std::size_t b = 0; b < weights.size(); ++b) {
    if (t >= points[b + 1]) {
      sum += weights[b];
    } else {
      if (t > points[b]) sum += weights[b] * (t - points[b]) / (points[b + 1] - points[b]);
      break;
    }
  }
  return std::min(sum, 1.0);
}

double EmpiricalShape::quantile(double p) const {
  if (!histogram()) {
    const auto m = static_cast<double>(points.size());
    const auto k = static_cast<std::size_t>(std::clamp(std::ceil(p * m) - 1.0, 0.0, m - 1.0));
    return points[k];
  }
  double below = 0.0;
  for (std::size_t b = 0; b < weights.size(); ++b) {
    if (weights[b] > 0.0 && (below + weights[b] >= p || b + 1 == weights.size())) {
      const double within = std::clamp((p - below) / weights[b], 0.0, 1.0);
      return points[b] + within * (points[b + 1] - points[b]);
    }
    below += weights[b];
  }
  return points.back();
}

double EmpiricalShape::sample(Engine& rng) const {
  if (!histogram()) {
    const auto m = static_cast<double>(points.size());
    return points[std::min(points.size() - 1, static_cast<std::size_t>(uniform01(rng) * m))];
  }
  return quantile(uniform01(rng));
}

double EmpiricalShape::cv() const {
  double second = 0.0;  // E[T^2] at mean 1
  if (!histogram()) {
    for (double p : points) second += p * p;
    second /= static_cast<double>(points.size());
  } else {
    for (std::size_t b = 0; b < weights.size(); ++b) {
      const double a = points[b], c = points[b + 1];
      second += weights[b] * (a * a + a * c + c * c) / 3.0;
    }
  }
  return std::sqrt(std::max(0.0, second - 1.0));
}

namespace {

// A law of `family` with one parameter set (the others keep their defaults).
TransitLaw law_with(TransitFamily family, double TransitLaw::*parameter = nullptr,
                    double value = 0.0) {
  TransitLaw law;
  law.family = family;
  if (parameter != nullptr) law.*parameter = value;
  return law;
}

}  // namespace

TransitLaw TransitLaw::exponential() {
  return law_with(TransitFamily::kExponential);
}
TransitLaw TransitLaw::erlang(int k) {
  return law_with(TransitFamily::kErlang, &TransitLaw::shape, k);
}
TransitLaw TransitLaw::gamma(double shape) {
  return law_with(TransitFamily::kGamma, &TransitLaw::shape, shape);
}
TransitLaw TransitLaw::uniform(double spread) {
  return law_with(TransitFamily::kUniform, &TransitLaw::spread, spread);
}
TransitLaw TransitLaw::lognormal(double cv) {
  return law_with(TransitFamily::kLognormal, &TransitLaw::cv, cv);
}
TransitLaw TransitLaw::of_shape(std::shared_ptr<const EmpiricalShape> shape) {
  TransitLaw law = law_with(TransitFamily::kEmpirical);
  law.empirical = std::move(shape);
  return law;
}

int TransitLaw::stages() const {
  return family == TransitFamily::kErlang ? static_cast<int>(shape) : 1;
}

bool TransitLaw::bounded() const {
  return family == TransitFamily::kFixed || family == TransitFamily::kUniform ||
         family == TransitFamily::kEmpirical;
}

double TransitLaw::coefficient_of_variation() const {
  switch (family) {
    case TransitFamily::kFixed:
      return 0.0;
    case TransitFamily::kExponential:
      return 1.0;
    case TransitFamily::kErlang:
    case TransitFamily::kGamma:
      return 1.0 / std::sqrt(shape);
    case TransitFamily::kUniform:
      return spread / std::sqrt(3.0);
    case TransitFamily::kLognormal:
      return cv;
    case TransitFamily::kEmpirical:
      return empirical->cv();
  }
  return 0.0;
}

double TransitLaw::cdf(double mean, double t) const {
  if (!(mean > 0.0) || is_fixed()) return t >= mean ? 1.0 : 0.0;
  if (!(t > 0.0)) return 0.0;
  switch (family) {
    case TransitFamily::kExponential:
    case TransitFamily::kErlang:
    case TransitFamily::kGamma: {
      const double k = gamma_shape(*this);
      return boost::math::cdf(boost::math::gamma_distribution<double>(k, mean / k), t);
    }
    case TransitFamily::kUniform: {
      const double a = mean * (1.0 - spread), b = mean * (1.0 + spread);
      return std::clamp((t - a) / (b - a), 0.0, 1.0);
    }
    case TransitFamily::kLognormal:
      return boost::math::cdf(lognormal_of(mean, cv), t);
    case TransitFamily::kEmpirical:
      return empirical->cdf(t / mean);
    case TransitFamily::kFixed:
      break;
  }
  return 1.0;
}

double TransitLaw::quantile(double mean, double p) const {
  if (!(mean > 0.0) || is_fixed()) return std::max(mean, 0.0);
  p = std::clamp(p, 0.0, 1.0);
  switch (family) {
    case TransitFamily::kExponential:
    case TransitFamily::kErlang:
    case TransitFamily::kGamma: {
      const double k = gamma_shape(*this);
      if (p >= 1.0) return std::numeric_limits<double>::infinity();
      return boost::math::quantile(boost::math::gamma_distribution<double>(k, mean / k), p);
    }
    case TransitFamily::kUniform:
      return mean * (1.0 - spread + 2.0 * spread * p);
    case TransitFamily::kLognormal:
      if (p >= 1.0) return std::numeric_limits<double>::infinity();
      if (p <= 0.0) return 0.0;
      return boost::math::quantile(lognormal_of(mean, cv), p);
    case TransitFamily::kEmpirical:
      return mean * empirical->quantile(p);
    case TransitFamily::kFixed:
      break;
  }
  return mean;
}

double TransitLaw::sample(double mean, Engine& rng) const {
  if (!(mean > 0.0) || is_fixed()) return std::max(mean, 0.0);
  switch (family) {
    case TransitFamily::kExponential:
      return mean * exponential1(rng);
    case TransitFamily::kErlang:
      // A sum of k ziggurat exponentials is cheaper than the gamma sampler for few stages.
      if (shape <= 32.0) return sum_of_exponential_stages(stages(), mean / shape, rng);
      [[fallthrough]];
    case TransitFamily::kGamma: {
      boost::random::gamma_distribution<double> gamma(shape, mean / shape);
      return gamma(rng);
    }
    case TransitFamily::kUniform:
      return mean * (1.0 - spread + 2.0 * spread * uniform01(rng));
    case TransitFamily::kLognormal: {
      const auto law = lognormal_of(mean, cv);
      boost::random::lognormal_distribution<double> lognormal(law.location(), law.scale());
      return lognormal(rng);
    }
    case TransitFamily::kEmpirical:
      return mean * empirical->sample(rng);
    case TransitFamily::kFixed:
      break;
  }
  return mean;
}

std::string TransitLaw::describe() const {
  switch (family) {
    case TransitFamily::kErlang:
      return fmt::format("erlang(k = {})", stages());
    case TransitFamily::kGamma:
      return fmt::format("gamma(shape = {})", shape);
    case TransitFamily::kUniform:
      return fmt::format("uniform(spread = {})", spread);
    case TransitFamily::kLognormal:
      return fmt::format("lognormal(cv = {})", cv);
    case TransitFamily::kEmpirical:
      return fmt::format("empirical({}, cv = {:.3g})", empirical->source, empirical->cv());
    default:
      return family_name(family);
  }
}

void check_transit_law(const TransitLaw& law, const std::string& prefix, Violations& out) {
  const auto finite = [](double v) { return std::isfinite(v) && std::abs(v) <= kMaxParameter; };
  switch (law.family) {
    case TransitFamily::kErlang:
      if (!finite(law.shape) || law.shape < 1.0 || law.shape != std::floor(law.shape))
        out.push_back(
            {prefix + "shape",
             fmt::format("erlang needs a whole number of stages k in 1..10^6, got {}", law.shape)});
      break;
    case TransitFamily::kGamma:
      if (!finite(law.shape) || !(law.shape > 0.0))
        out.push_back(
            {prefix + "shape", fmt::format("gamma needs a shape in (0, 10^6], got {}", law.shape)});
      break;
    case TransitFamily::kUniform:
      if (!finite(law.spread) || !(law.spread > 0.0) || law.spread > 1.0)
        out.push_back(
            {prefix + "spread",
             fmt::format("uniform on mean * [1 - spread, 1 + spread] needs 0 < spread <= 1 (0 "
                         "is a = b: use law = \"fixed\"; above 1, a < 0), got {}",
                         law.spread)});
      break;
    case TransitFamily::kLognormal:
      if (!finite(law.cv) || !(law.cv > 0.0))
        out.push_back({prefix + "cv",
                       fmt::format("lognormal needs a coefficient of variation in (0, 10^6], got "
                                   "{} (0 is law = \"fixed\")",
                                   law.cv)});
      break;
    case TransitFamily::kEmpirical:
      if (!law.empirical || law.empirical->points.empty())
        out.push_back({prefix + "file", "an empirical law needs its samples or histogram"});
      break;
    case TransitFamily::kFixed:
    case TransitFamily::kExponential:
      break;
  }
}

}  // namespace popsim
