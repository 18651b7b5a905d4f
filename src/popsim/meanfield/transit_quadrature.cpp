#include "popsim/meanfield/detail/transit_quadrature.hpp"

#include <algorithm>
#include <boost/math/special_functions/erf.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>

namespace popsim::meanfield_detail {
namespace {

// Moments of the law over a cell [a, b] about its centre c: out[k] = E[(T - c)^k; a <= T < b].
using Moments = double[4];

// From the raw partial moments raw[j] = E[T^j; a <= T < b] (binomial shift).
void centred(const double raw[4], double c, Moments out) {
  out[0] = raw[0];
  out[1] = raw[1] - c * raw[0];
  out[2] = raw[2] - 2.0 * c * raw[1] + c * c * raw[0];
  out[3] = raw[3] - 3.0 * c * raw[2] + 3.0 * c * c * raw[1] - c * c * c * raw[0];
}

// The probability of (x1, x2] under a distribution with lower and upper tails `lower(x)` and
// `upper(x)`: from the tail where both ends lie, so that a thin cell loses no digits.
template <class Lower, class Upper>
double between(double x1, double x2, double median, Lower lower, Upper upper) {
  return x1 >= median ? upper(x1) - upper(x2) : lower(x2) - lower(x1);
}

void gamma_moments(double shape, double scale, double a, double b, Moments out) {
  double raw[4];
  for (int j = 0; j < 4; ++j) {
    const double s = shape + j;
    const double factor = std::pow(scale, j) * boost::math::tgamma_ratio(s, shape);
    const double lo = a / scale, hi = b / scale;
    raw[j] = factor * between(
                          lo, hi, s, [s](double x) { return boost::math::gamma_p(s, x); },
                          [s](double x) { return boost::math::gamma_q(s, x); });
  }
  centred(raw, 0.5 * (a + b), out);
}

void lognormal_moments(double mean, double cv, double a, double b, Moments out) {
  const double s2 = std::log1p(cv * cv), sigma = std::sqrt(s2), mu = std::log(mean) - 0.5 * s2;
  const auto lower = [](double z) { return 0.5 * boost::math::erfc(-z / std::sqrt(2.0)); };
  const auto upper = [](double z) { return 0.5 * boost::math::erfc(z / std::sqrt(2.0)); };
  double raw[4];
  for (int j = 0; j < 4; ++j) {
    const double za = a > 0.0 ? (std::log(a) - mu) / sigma - j * sigma : -INFINITY;
    const double zb = (std::log(b) - mu) / sigma - j * sigma;
    raw[j] = std::exp(j * mu + 0.5 * j * j * s2) * between(za, zb, 0.0, lower, upper);
  }
  centred(raw, 0.5 * (a + b), out);
}

// A uniform density `density` on [lo, hi] (clipped to the cell), about c.
void add_uniform_piece(double lo, double hi, double density, double c, Moments out) {
  if (!(hi > lo)) return;
  for (int k = 0; k < 4; ++k)
    out[k] += density * (std::pow(hi - c, k + 1) - std::pow(lo - c, k + 1)) / (k + 1);
}

void cell_moments(const TransitLaw& law, double mean, double a, double b, bool last, Moments out) {
  const double c = 0.5 * (a + b);
  std::fill(out, out + 4, 0.0);
  switch (law.family) {
    case TransitFamily::kExponential:
      gamma_moments(1.0, mean, a, b, out);
      return;
    case TransitFamily::kErlang:
    case TransitFamily::kGamma:
      gamma_moments(law.shape, mean / law.shape, a, b, out);
      return;
    case TransitFamily::kLognormal:
      lognormal_moments(mean, law.cv, a, b, out);
      return;
    case TransitFamily::kUniform: {
      const double lo = mean * (1.0 - law.spread), hi = mean * (1.0 + law.spread);
      add_uniform_piece(std::max(a, lo), std::min(b, hi), 1.0 / (hi - lo), c, out);
      return;
    }
    case TransitFamily::kEmpirical: {
      const EmpiricalShape& shape = *law.empirical;
      if (!shape.histogram()) {
        const double share = 1.0 / static_cast<double>(shape.points.size());
        for (double p : shape.points) {
          const double u = mean * p;
          if (u >= a && (u < b || (last && u <= b)))
            for (int k = 0; k < 4; ++k) out[k] += share * std::pow(u - c, k);
        }
        return;
      }
      for (std::size_t bin = 0; bin < shape.weights.size(); ++bin) {
        const double lo = mean * shape.points[bin], hi = mean * shape.points[bin + 1];
        add_uniform_piece(std::max(a, lo), std::min(b, hi), shape.weights[bin] / (hi - lo), c, out);
      }
      return;
    }
    case TransitFamily::kFixed:
      break;
  }
}

double support_start(const TransitLaw& law, double mean) {
  if (law.family == TransitFamily::kUniform) return mean * (1.0 - law.spread);
  if (law.family == TransitFamily::kEmpirical) return mean * law.empirical->points.front();
  return 0.0;
}

// The Gauss rule of two nodes for the cell's moments about c (one node where the cell's mass
// sits at one point).
void gauss_nodes(const Moments m, double a, double b, std::vector<QuadratureNode>& out) {
  if (!(m[0] > 0.0)) return;
  const double c = 0.5 * (a + b);
  const double mean = m[1] / m[0];
  const double var = m[2] / m[0] - mean * mean;
  const double width = b - a;
  if (!(var > 1e-20 * width * width)) {
    out.push_back({std::clamp(c + mean, a, b), m[0]});
    return;
  }
  const double k3 = m[3] / m[0] - 3.0 * mean * (m[2] / m[0]) + 2.0 * mean * mean * mean;
  const double half = k3 / (2.0 * var);
  const double root = std::sqrt(half * half + var);
  const double s1 = half - root, s2 = half + root;  // about the cell's mean
  const double w1 = s2 / (s2 - s1);
  out.push_back({std::clamp(c + mean + s1, a, b), m[0] * w1});
  out.push_back({std::clamp(c + mean + s2, a, b), m[0] * (1.0 - w1)});
}

}  // namespace

double transit_cut(const TransitLaw& law, double mean) {
  if (law.family == TransitFamily::kUniform) return mean * (1.0 + law.spread);
  if (law.family == TransitFamily::kEmpirical) return mean * law.empirical->largest();
  return law.quantile(mean, 1.0 - kTransitTail);
}

std::vector<QuadratureNode> transit_quadrature(const TransitLaw& law, double mean, double step) {
  std::vector<QuadratureNode> nodes;
  const double cut = transit_cut(law, mean);
  double a = support_start(law, mean);
  double total = 0.0;
  while (a < cut) {
    const double width = step * std::max(2.0, a / mean);
    double b = a + width;
    // No sliver of a cell at the end: the last one may be up to 1.5 widths.
    if (b + 0.5 * width >= cut) b = cut;
    Moments m;
    cell_moments(law, mean, a, b, b == cut, m);
    const std::size_t before = nodes.size();
    gauss_nodes(m, a, b, nodes);
    for (std::size_t k = before; k < nodes.size(); ++k) total += nodes[k].weight;
    a = b;
  }
  // The mass beyond the cut (and the rounding of the cells' masses) arrives at the cut.
  const double rest = 1.0 - total;
  if (nodes.empty() || nodes.back().lag < cut)
    nodes.push_back({cut, rest});
  else
    nodes.back().weight += rest;
  for (QuadratureNode& node : nodes) node.lag = std::max(node.lag, step);
  return nodes;
}

}  // namespace popsim::meanfield_detail
