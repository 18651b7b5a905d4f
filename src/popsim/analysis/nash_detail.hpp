// Internal to the Nash equilibrium search: the exact solve on a support shared by support
// enumeration and the polishing of extragradient iterates, and the bookkeeping of results.
#pragma once

#include <optional>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/game.hpp"

namespace popsim::detail {

// Newton's method on F_S(x) = v 1, sum x_S = 1, x = 0 off S, from `start` (one step is exact
// for a linear game). Each step is the minimum-norm least-squares solution, so a singular
// (degenerate) system yields the solution nearest the start when the equations are
// consistent. Returns the state on the simplex (entries >= -1e-12 clamped to 0, renormalized)
// or nothing when the equations have no solution or it leaves the nonnegative orthant.
std::optional<Vector> equalize_on_support(const Game& game, const std::vector<Index>& support,
                                          const Vector& start);

// x with every nonzero entry replaced by the double nearest the simplest fraction p / q
// (q <= 10^6) within 1e-9 relative, when that point is an equilibrium whose support system
// (equal payoffs on the support, mass 1) holds at least as well, to rounding; x itself
// otherwise, e.g. when an entry is irrational.
Vector polished_to_fractions(const Game& game, const Vector& x);

// Appends x unless an equilibrium within 1e-9 (max norm) is already listed.
void add_unique(std::vector<Vector>& equilibria, const Vector& x);

// Decreasing lexicographic order: pure e_1 first.
void sort_equilibria(std::vector<Vector>& equilibria);

}  // namespace popsim::detail
