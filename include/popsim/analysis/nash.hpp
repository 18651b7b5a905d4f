// Nash equilibria of a game on the simplex, each verified against the Nash inequality to 1e-9.
#pragma once

#include <string>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/population.hpp"

namespace popsim {

// All of them by support enumeration for linear games with n <= 10, otherwise a projection /
// extragradient solution (unique for strictly contractive games).
std::vector<Vector> nash_equilibria(const Game& game);

struct NashResult {
  std::vector<Vector> equilibria;  // verified, deduplicated, in decreasing lexicographic order
  bool exhaustive = false;
  std::string method;  // "support enumeration" or "extragradient"
};
NashResult find_nash_equilibria(const Game& game);

// The equilibria of a multi-population game on the flat state (population q on its simplex
// scaled by masses[q], each on its own best responses): support enumeration over the products
// of the populations' supports for linear games with at most 10^5 of them (a support whose
// system is singular, a continuum of equilibria, is skipped: not exhaustive), extragradient
// with the projection population by population otherwise.
NashResult multi_population_equilibria(const Game& game, const Layout& layout,
                                       const std::vector<double>& masses);

// ---- What the functions above are built from ----

// Nash gap max_j p_j - x.p at a simplex state x, p = F(x): zero exactly at equilibria, the
// largest gain a deviating agent could make.
double nash_gap(const Game& game, const Vector& x);

// The Nash inequality to 1e-9 (relative to max(1, |p|_inf)) and x on the simplex to 1e-12.
bool is_nash_equilibrium(const Game& game, const Vector& x);

// Euclidean projection onto the simplex {x >= 0, sum x = 1} (sort-based, exact zeros).
Vector project_to_simplex(const Vector& v);

// All equilibria of a linear game by support enumeration (n <= 10). Where a support's system
// is singular (a continuum of equilibria), the representative nearest the support's barycenter.
std::vector<Vector> nash_by_support_enumeration(const LinearGame& game);

// Extragradient (Korpelevich) on the simplex from the barycenter, then an exact solve on the
// support found; empty when nothing passes the Nash check (e.g. a non-contractive game).
std::vector<Vector> nash_by_extragradient(const Game& game);

}  // namespace popsim
