// Game analysis that a user runs before simulating (`popsim check`): contractivity, the Jacobian
// bound B, the Nash equilibria, the largest admissible revision scale, Algorithm 1's constants.
#pragma once

#include <string>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

struct Contractivity {
  bool contractive = false;
  // Largest eigenvalue of the symmetric part of DF restricted to the tangent space
  // {z : sum z = 0}: exact for linear games, the maximum over a documented deterministic sample
  // of X_ext otherwise. Contractive when <= 1e-12 max(1, B) (B = max ||DF||_2, for rounding).
  double eigenvalue = 0.0;
  bool exact = false;     // linear game (DF constant): one evaluation is the whole answer
  Index sample_size = 0;  // states of X_ext at which DF was evaluated
};
Contractivity contractivity(const Game& game);

// Nash equilibria on the simplex, each verified against the Nash inequality to 1e-9:
// all of them by support enumeration for linear games with n <= 10, otherwise a projection /
// extragradient solution (unique for strictly contractive games).
std::vector<Vector> nash_equilibria(const Game& game);

// The largest protocol scale (rho) for which every switch probability row sums to at most 1
// on all of X_ext. Exact for Smith on a linear game (the maximum sits at a vertex of X_ext);
// infinity for logit, whose probabilities are admissible for every eta.
double largest_admissible_scale(const Game& game, const Protocol& protocol);

struct GameAnalysis {
  Index n = 0;
  Contractivity contractivity;
  double B = 0.0;  // max ||DF||_2 over X_ext
  std::vector<Vector> nash_equilibria;
  double rho_max = 0.0;
  bool rho_admissible = false;
  double M = 0.0;  // Algorithm 1's constant (paper's formula)
  double d_max = 0.0;
  // How the numbers above were obtained (see the detailed entry points below).
  bool nash_exhaustive = false;     // every equilibrium was found (support enumeration)
  std::string nash_method;          // "support enumeration" or "extragradient"
  bool rho_max_exact = false;       // false: estimated from a deterministic sample of X_ext
  bool algorithm1_applies = false;  // Smith protocol; M is 0 otherwise
};
GameAnalysis analyze(const Game& game, const Protocol& protocol, const Delays& delays);

// ---- Detailed entry points (what the functions above are built from) ----

// Nash gap max_j p_j - x.p at a simplex state x, p = F(x): zero exactly at equilibria, the
// largest gain a deviating agent could make.
double nash_gap(const Game& game, const Vector& x);

// The Nash inequality to 1e-9 (relative to max(1, |p|_inf)) and x on the simplex to 1e-12.
bool is_nash_equilibrium(const Game& game, const Vector& x);

// Euclidean projection onto the simplex {x >= 0, sum x = 1} (sort-based, exact zeros).
Vector project_to_simplex(const Vector& v);

struct NashResult {
  std::vector<Vector> equilibria;  // verified, deduplicated, in decreasing lexicographic order
  bool exhaustive = false;
  std::string method;
};
NashResult find_nash_equilibria(const Game& game);

// All equilibria of a linear game by support enumeration (n <= 10). Where a support's system
// is singular (a continuum of equilibria), the representative nearest the support's barycenter.
std::vector<Vector> nash_by_support_enumeration(const LinearGame& game);

// Extragradient (Korpelevich) on the simplex from the barycenter, then an exact solve on the
// support found; empty when nothing passes the Nash check (e.g. a non-contractive game).
std::vector<Vector> nash_by_extragradient(const Game& game);

struct AdmissibleScale {
  double value = 0.0;  // +infinity when no scale can violate the bound (logit, constant F)
  bool exact = false;  // false: maximum over a deterministic sample of X_ext plus refinement
};
AdmissibleScale admissible_scale(const Game& game, const Protocol& protocol);

// The scenario's scale is admissible when it is at most rho_max up to a relative 1e-12 (so
// that a decimal rounding of an exact bound such as 1/3 is accepted).
bool scale_is_admissible(double scale, double rho_max);

}  // namespace popsim
