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

}  // namespace popsim
