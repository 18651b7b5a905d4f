// analyze(): everything `popsim check` reports, from the pieces of contractivity.cpp, nash*.cpp,
// admissible.cpp and algorithm1_constants.cpp.
#include "popsim/analysis/analysis.hpp"

namespace popsim {

GameAnalysis analyze(const Game& game, const Protocol& protocol, const Delays& delays) {
  GameAnalysis analysis;
  analysis.n = game.size();
  analysis.contractivity = contractivity(game);
  analysis.B = jacobian_bound(game);

  NashResult nash = find_nash_equilibria(game);
  analysis.nash_equilibria = std::move(nash.equilibria);
  analysis.nash_exhaustive = nash.exhaustive;
  analysis.nash_method = std::move(nash.method);

  const AdmissibleScale admissible = admissible_scale(game, protocol);
  analysis.rho_max = admissible.value;
  analysis.rho_max_exact = admissible.exact;
  // Logit's eta is not a revision scale: every eta is admissible.
  analysis.rho_admissible =
      protocol.always_admissible() || scale_is_admissible(protocol.scale(), admissible.value);

  // Algorithm 1 is built on Smith's storage function; M uses its rho.
  analysis.algorithm1_applies = protocol.is_smith();
  if (analysis.algorithm1_applies)
    analysis.M = algorithm1_M(analysis.n, protocol.scale(), analysis.B, delays);
  analysis.d_max = delays.max();
  return analysis;
}

}  // namespace popsim
