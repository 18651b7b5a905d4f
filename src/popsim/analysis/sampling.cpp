#include "sampling.hpp"

#include <algorithm>
#include <cmath>

namespace popsim::detail {
namespace {

// C(m + n, n), the size of the lattice of denominator m, in floating point (no overflow).
double lattice_size(Index n, Index m) {
  double count = 1.0;
  for (Index k = 1; k <= m; ++k) count *= static_cast<double>(n + k) / static_cast<double>(k);
  return count;
}

// Appends every k / m with sum k <= m, in lexicographic order of k.
void append_lattice(Index n, Index m, std::vector<Vector>& out) {
  std::vector<Index> k(static_cast<std::size_t>(n), 0);
  Index used = 0;  // sum of k
  const auto point = [&] {
    Vector x(n);
    for (Index i = 0; i < n; ++i) x[i] = static_cast<double>(k[i]) / static_cast<double>(m);
    return x;
  };
  while (true) {
    out.push_back(point());
    if (used < m) {  // room left: grow the last coordinate
      ++k[n - 1];
      ++used;
      continue;
    }
    // Full: clear the rightmost nonzero coordinate and carry into the one before it.
    Index j = n - 1;
    while (k[j] == 0) --j;
    if (j == 0) return;  // k = (m, 0, ..., 0), the last point
    used -= k[j] - 1;
    k[j] = 0;
    ++k[j - 1];
  }
}

}  // namespace

std::vector<Vector> extended_vertices(Index n) {
  std::vector<Vector> vertices{Vector::Zero(n)};
  for (Index i = 0; i < n; ++i) vertices.push_back(Vector::Unit(n, i));
  return vertices;
}

std::vector<Vector> extended_state_sample(Index n, std::size_t max_points) {
  const Vector barycenter = Vector::Constant(n, 1.0 / static_cast<double>(n));
  std::vector<Vector> sample;
  const double budget = static_cast<double>(max_points);
  if (lattice_size(n, 1) + 2.0 > budget) {
    sample = {Vector::Zero(n), barycenter, 0.5 * barycenter};
    for (Index i = 0; i < n && sample.size() < max_points; ++i)
      sample.push_back(Vector::Unit(n, i));
    return sample;
  }
  Index m = 1;
  while (m < 64 && lattice_size(n, m + 1) + 2.0 <= budget) ++m;
  sample.reserve(static_cast<std::size_t>(lattice_size(n, m)) + 2);
  append_lattice(n, m, sample);
  sample.push_back(barycenter);
  sample.push_back(0.5 * barycenter);
  return sample;
}

std::vector<Vector> product_states(const std::vector<std::vector<Vector>>& factors,
                                   const std::vector<double>& masses, std::size_t max_points) {
  double combinations = 1.0;
  Index n = 0;
  for (const auto& factor : factors) {
    combinations *= static_cast<double>(factor.size());
    n += factor.front().size();
  }
  const double count = std::min(combinations, static_cast<double>(max_points));
  const double stride = combinations / count;
  std::vector<Vector> states;
  for (double k = 0; k < count; k += 1.0) {
    // The combination at position floor(k * stride), decoded digit by digit.
    double position = std::floor(k * stride);
    Vector x(n);
    Index offset = 0;
    for (std::size_t q = 0; q < factors.size(); ++q) {
      const double radix = static_cast<double>(factors[q].size());
      const auto digit = static_cast<std::size_t>(std::fmod(position, radix));
      position = std::floor(position / radix);
      const Vector& part = factors[q][digit];
      x.segment(offset, part.size()) = masses[q] * part;
      offset += part.size();
    }
    states.push_back(std::move(x));
  }
  return states;
}

}  // namespace popsim::detail
