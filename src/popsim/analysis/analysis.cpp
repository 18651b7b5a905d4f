// analyze(): everything `popsim check` reports, from the pieces of contractivity.cpp, nash*.cpp,
// admissible.cpp and algorithm1_constants.cpp.
#include "popsim/analysis/analysis.hpp"

#include <algorithm>
#include <limits>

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

ProblemAnalysis analyze(const Problem& problem) {
  ProblemAnalysis result;
  if (problem.population_count() == 1) {
    const Population& only = problem.populations.front();
    result.game = analyze(problem.game, only.protocol, only.delays);
    result.populations.push_back({only.name, result.game.n, only.mass, result.game.B,
                                  result.game.rho_max, result.game.rho_max_exact,
                                  result.game.rho_admissible, result.game.algorithm1_applies,
                                  result.game.M, result.game.d_max});
    return result;
  }
  const Game game = flat_game(problem);
  const Layout layout = problem.layout();
  std::vector<double> masses;
  for (const Population& p : problem.populations) masses.push_back(p.mass);
  GameAnalysis& a = result.game;
  a.n = game.size();
  a.contractivity = contractivity(game, layout, masses);
  // Classes sharing one game: the game's own B, the constant their Algorithm 1 uses
  // (algorithm1_constants.hpp), not the P-times-larger bound of the tiled flat game.
  a.B = problem.coupling == Coupling::kShared ? jacobian_bound(problem.game) : jacobian_bound(game);
  NashResult nash = problem.coupling == Coupling::kShared
                        ? find_nash_equilibria(problem.game)
                        : multi_population_equilibria(game, layout, masses);
  a.nash_equilibria = std::move(nash.equilibria);
  a.nash_exhaustive = nash.exhaustive;
  a.nash_method = std::move(nash.method);
  a.rho_max = std::numeric_limits<double>::infinity();
  a.rho_admissible = a.rho_max_exact = a.algorithm1_applies = true;
  for (int q = 0; q < problem.population_count(); ++q) {
    const Population& p = problem.populations[static_cast<std::size_t>(q)];
    PopulationAnalysis pa{p.name, problem.size_of(q), p.mass, population_constants(problem, q).B};
    const AdmissibleScale admissible = admissible_scale(game, p.protocol, layout, masses, q);
    pa.rho_max = admissible.value;
    pa.rho_max_exact = admissible.exact;
    pa.rho_admissible =
        p.protocol.always_admissible() || scale_is_admissible(p.protocol.scale(), admissible.value);
    pa.algorithm1_applies = p.protocol.is_smith();
    if (pa.algorithm1_applies)
      pa.M = algorithm1_M(problem.size_of(q), p.protocol.scale(), pa.B, p.delays);
    pa.d_max = p.delays.max();
    a.rho_max = std::min(a.rho_max, pa.rho_max);
    a.rho_admissible = a.rho_admissible && pa.rho_admissible;
    a.rho_max_exact = a.rho_max_exact && pa.rho_max_exact;
    a.algorithm1_applies = a.algorithm1_applies && pa.algorithm1_applies;
    a.M = std::max(a.M, pa.M);
    a.d_max = std::max(a.d_max, pa.d_max);
    result.populations.push_back(pa);
  }
  return result;
}

}  // namespace popsim
