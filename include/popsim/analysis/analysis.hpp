// Everything `popsim check` reports about a problem's game before simulating: contractivity,
// the Jacobian bound B, the Nash equilibria, the largest admissible revision scale, Algorithm 1's
// constants. The pieces are in contractivity.hpp, nash.hpp, admissible.hpp and
// algorithm1_constants.hpp.
#pragma once

#include <string>
#include <vector>

#include "popsim/analysis/admissible.hpp"
#include "popsim/analysis/algorithm1_constants.hpp"
#include "popsim/analysis/contractivity.hpp"
#include "popsim/analysis/nash.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/problem.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

struct GameAnalysis {
  Index n = 0;
  Contractivity contractivity;
  double B = 0.0;  // max ||DF||_2 over X_ext
  std::vector<Vector> nash_equilibria;
  double rho_max = 0.0;
  bool rho_admissible = false;
  double M = 0.0;  // Algorithm 1's constant (paper's formula)
  double d_max = 0.0;
  // How the numbers above were obtained.
  bool nash_exhaustive = false;     // every equilibrium was found (support enumeration)
  std::string nash_method;          // "support enumeration" or "extragradient"
  bool rho_max_exact = false;       // false: estimated from a deterministic sample of X_ext
  bool algorithm1_applies = false;  // Smith protocol; M is 0 otherwise
};
GameAnalysis analyze(const Game& game, const Protocol& protocol, const Delays& delays);

// One population's part of the analysis of a problem with several.
struct PopulationAnalysis {
  std::string name;
  Index n = 0;
  double mass = 1.0;
  double B = 0.0;        // bound of its block of DF (every population's state)
  double rho_max = 0.0;  // of its protocol, over every population's states
  bool rho_max_exact = false;
  bool rho_admissible = false;
  bool algorithm1_applies = false;
  double M = 0.0;  // the paper's formula with its strategies, rho, B and delays
  double d_max = 0.0;
};

// A problem's analysis: for one population, analyze() of its game, protocol and delays; for
// several, the multi-population game on the flat state (contractivity on the product of the
// tangent spaces, B of the whole DF, the equilibria dist_ne measures against: problem_equilibria
// in analysis/quantities.hpp), with each population's own bounds. rho_max, rho_admissible, M
// and d_max of the GameAnalysis are then the smallest rho_max, all admissible, the largest M
// and d_max.
struct ProblemAnalysis {
  GameAnalysis game;
  std::vector<PopulationAnalysis> populations;  // one per population (also when there is one)
};
ProblemAnalysis analyze(const Problem& problem);

}  // namespace popsim
