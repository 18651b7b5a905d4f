// Nash equilibria of a multi-population game: every population on its own best responses, each
// population's state on its simplex scaled by its mass. Linear games of few strategies by
// support enumeration over the products of the populations' supports; otherwise Korpelevich's
// extragradient iteration with the projection taken population by population.
#include <algorithm>
#include <cmath>

#include "popsim/analysis/algorithm1_constants.hpp"
#include "popsim/analysis/nash.hpp"

namespace popsim {
namespace {

// Support enumeration while the products of supports are at most this many.
constexpr double kMaxSupportCombinations = 1e5;
constexpr double kTolerance = 1e-9;

Vector project_blocks(const Vector& v, const Layout& layout, const std::vector<double>& masses) {
  Vector x(v.size());
  for (int q = 0; q < layout.populations(); ++q) {
    const Block& b = layout.block(q);
    const double m = masses[static_cast<std::size_t>(q)];
    x.segment(b.offset, b.size) = m * project_to_simplex(v.segment(b.offset, b.size) / m);
  }
  return x;
}

// The largest gain of a deviating agent over all populations: max_i p_i - x^q.p^q / m_q.
double multi_nash_gap(const Vector& x, const Vector& p, const Layout& layout,
                      const std::vector<double>& masses) {
  double gap = 0.0;
  for (int q = 0; q < layout.populations(); ++q) {
    const Block& b = layout.block(q);
    const auto xq = x.segment(b.offset, b.size);
    const auto pq = p.segment(b.offset, b.size);
    gap = std::max(gap, pq.maxCoeff() - xq.dot(pq) / masses[static_cast<std::size_t>(q)]);
  }
  return gap;
}

bool is_multi_equilibrium(const Game& game, const Vector& x, const Layout& layout,
                          const std::vector<double>& masses) {
  if (!x.allFinite() || (x.array() < -1e-12).any()) return false;
  for (int q = 0; q < layout.populations(); ++q) {
    const Block& b = layout.block(q);
    if (std::abs(x.segment(b.offset, b.size).sum() - masses[static_cast<std::size_t>(q)]) > 1e-12)
      return false;
  }
  const Vector p = game.payoff(x);
  const double scale = std::max(1.0, p.cwiseAbs().maxCoeff());
  return multi_nash_gap(x, p, layout, masses) <= kTolerance * scale;
}

// The equilibrium with these supports (one bit mask per population), if the system has a unique
// solution that is one: payoffs equal to v_q on population q's support, masses m_q.
std::optional<Vector> solve_supports(const LinearGame& g, const Layout& layout,
                                     const std::vector<double>& masses,
                                     const std::vector<unsigned>& supports) {
  std::vector<Index> on;  // flat indices in the supports
  std::vector<int> owner;
  for (int q = 0; q < layout.populations(); ++q)
    for (Index i = 0; i < layout.block(q).size; ++i)
      if (supports[static_cast<std::size_t>(q)] & (1u << i)) {
        on.push_back(layout.block(q).offset + i);
        owner.push_back(q);
      }
  const auto k = static_cast<Index>(on.size());
  const Index P = layout.populations();
  Matrix system = Matrix::Zero(k + P, k + P);
  Vector rhs = Vector::Zero(k + P);
  for (Index row = 0; row < k; ++row) {  // (A x)_i - v_q = -c_i
    for (Index col = 0; col < k; ++col) system(row, col) = g.A(on[row], on[col]);
    system(row, k + owner[static_cast<std::size_t>(row)]) = -1.0;
    rhs[row] = -g.c[on[row]];
  }
  for (Index col = 0; col < k; ++col) system(k + owner[static_cast<std::size_t>(col)], col) = 1.0;
  for (Index q = 0; q < P; ++q) rhs[k + q] = masses[static_cast<std::size_t>(q)];
  const Eigen::FullPivLU<Matrix> lu(system);
  if (!lu.isInvertible()) return std::nullopt;
  const Vector solution = lu.solve(rhs);
  Vector x = Vector::Zero(layout.strategies());
  for (Index col = 0; col < k; ++col) {
    if (solution[col] < -1e-12) return std::nullopt;
    x[on[col]] = std::max(solution[col], 0.0);
  }
  return x;
}

std::vector<Vector> by_support_enumeration(const LinearGame& g, const Layout& layout,
                                           const std::vector<double>& masses) {
  const Game game = Game::matrix(g.A, g.c);
  std::vector<unsigned> supports(static_cast<std::size_t>(layout.populations()), 1u);
  std::vector<Vector> found;
  for (;;) {
    if (auto x = solve_supports(g, layout, masses, supports);
        x && is_multi_equilibrium(game, *x, layout, masses)) {
      const bool seen = std::any_of(found.begin(), found.end(),
                                    [&](const Vector& z) { return (z - *x).norm() <= 1e-9; });
      if (!seen) found.push_back(*x);
    }
    // The next combination, population 1's support varying fastest.
    std::size_t q = 0;
    for (; q < supports.size(); ++q) {
      const unsigned full = (1u << layout.block(static_cast<int>(q)).size) - 1u;
      if (supports[q] < full) {
        ++supports[q];
        break;
      }
      supports[q] = 1u;
    }
    if (q == supports.size()) break;
  }
  return found;
}

std::vector<Vector> by_extragradient(const Game& game, const Layout& layout,
                                     const std::vector<double>& masses) {
  const double gamma = 0.5 / std::max(jacobian_bound(game), 1e-12);
  Vector x(layout.strategies());
  for (int q = 0; q < layout.populations(); ++q) {
    const Block& b = layout.block(q);
    x.segment(b.offset, b.size)
        .setConstant(masses[static_cast<std::size_t>(q)] / static_cast<double>(b.size));
  }
  Vector p(x.size());
  for (long iteration = 0; iteration < 200000; ++iteration) {
    game.payoff(x, p);
    if (!p.allFinite()) return {};
    if (iteration % 16 == 0 &&
        multi_nash_gap(x, p, layout, masses) <= 1e-13 * std::max(1.0, p.cwiseAbs().maxCoeff()))
      break;
    const Vector y = project_blocks(x + gamma * p, layout, masses);
    game.payoff(y, p);
    x = project_blocks(x + gamma * p, layout, masses);
  }
  if (is_multi_equilibrium(game, x, layout, masses)) return {x};
  return {};
}

}  // namespace

NashResult multi_population_equilibria(const Game& game, const Layout& layout,
                                       const std::vector<double>& masses) {
  double combinations = 1.0;
  for (int q = 0; q < layout.populations(); ++q)
    combinations *= std::ldexp(1.0, static_cast<int>(layout.block(q).size)) - 1.0;
  NashResult result;
  const auto* linear = std::get_if<LinearGame>(&game.model());
  if (linear != nullptr && combinations <= kMaxSupportCombinations) {
    result.equilibria = by_support_enumeration(*linear, layout, masses);
    result.method = "support enumeration";
    // Supports whose system is singular (a continuum of equilibria) were skipped.
    result.exhaustive = false;
  } else {
    result.equilibria = by_extragradient(game, layout, masses);
    result.method = "extragradient";
  }
  std::sort(result.equilibria.begin(), result.equilibria.end(),
            [](const Vector& a, const Vector& b) {
              return std::lexicographical_compare(b.begin(), b.end(), a.begin(), a.end());
            });
  return result;
}

}  // namespace popsim
