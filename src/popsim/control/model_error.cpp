#include "model_error.hpp"

#include <cstdint>
#include <string>

#include "popsim/core/error.hpp"

namespace popsim {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw InputError(InputLocation{"", 0, "rate." + key}, what);
}

// +1 or -1, a fixed pseudo-random pattern over (i, j) (a multiplicative hash), so that a
// payoff error is not a mere rescaling of the game.
double sign_of(Index i, Index j) {
  std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull +
                    static_cast<std::uint64_t>(j + 1) * 0xC2B2AE3D27D4EB4Full;
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 32;
  return (h & 1u) != 0 ? 1.0 : -1.0;
}

Game perturbed_game(const Game& game, double error) {
  if (const auto* linear = std::get_if<LinearGame>(&game.model())) {
    Matrix A = linear->A;
    Vector c = linear->c;
    for (Index i = 0; i < A.rows(); ++i) {
      for (Index j = 0; j < A.cols(); ++j) A(i, j) *= 1.0 + error * sign_of(i, j);
      c[i] *= 1.0 + error * sign_of(i, -1);
    }
    return Game::matrix(A, c);
  }
  if (const auto* congestion = std::get_if<CongestionGame>(&game.model())) {
    Vector alpha = congestion->alpha, beta = congestion->beta;
    for (Index i = 0; i < alpha.size(); ++i) {
      alpha[i] *= 1.0 + error * sign_of(i, 0);
      beta[i] *= 1.0 + error * sign_of(i, 1);
    }
    return Game::congestion(alpha, beta, congestion->exponent, congestion->resource);
  }
  fail("model_payoffs", "applies to matrix and congestion games only");
}

}  // namespace

Problem believed_problem(const Problem& problem, const PredictiveSpec& spec) {
  Problem model = problem;
  Population& population = model.populations.front();
  if (spec.model_rho != 1.0) {
    const auto* smith = std::get_if<Smith>(&population.protocol.model());
    if (smith == nullptr) fail("model_rho", "needs protocol.kind = \"smith\"");
    Smith wrong = *smith;
    wrong.rho *= spec.model_rho;
    population.protocol = Protocol(wrong);
  }
  if (spec.model_delays != 1.0) population.delays.d *= spec.model_delays;
  if (spec.model_payoffs != 0.0) model.game = perturbed_game(problem.game, spec.model_payoffs);
  return model;
}

}  // namespace popsim
