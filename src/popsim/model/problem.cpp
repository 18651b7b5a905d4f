#include "popsim/model/problem.hpp"

#include <fmt/format.h>

#include <cmath>

#include "popsim/core/parameters.hpp"

namespace popsim {
namespace {

constexpr Index kMaxStrategies = 1000;  // the analysis alone is O(n^3)
// Payoffs, their differences and squares (the storage function), and products with rates and
// delays stay finite below this.
constexpr double kMaxMagnitude = 1e100;

bool sane(const Matrix& m) {
  return m.allFinite() && (m.size() == 0 || m.cwiseAbs().maxCoeff() <= kMaxMagnitude);
}

void check_numbers(const Matrix& m, const char* key, Violations& out) {
  if (!sane(m))
    out.push_back({key,
                   "entries must be finite numbers of magnitude at most 1e100 (larger ones "
                   "overflow the model's computations)"});
}

// The key a game's size is reported against.
const char* size_key(const Game& game) {
  if (game.is_linear()) return "game.A";
  return std::holds_alternative<CongestionGame>(game.model()) ? "game.alpha" : "game";
}

// False when the game's size is unusable, so that nothing sized by it is checked.
bool check_game(const Game& game, Violations& out) {
  const std::size_t before = out.size();
  if (const auto* linear = std::get_if<LinearGame>(&game.model())) {
    if (linear->A.rows() != linear->A.cols())
      out.push_back({"game.A", fmt::format("must be square, got {} rows of {} entries",
                                           linear->A.rows(), linear->A.cols())});
    else if (linear->c.size() != linear->A.rows())
      out.push_back({"game.c", fmt::format("needs {} entries (one per strategy), got {}",
                                           linear->A.rows(), linear->c.size())});
    check_numbers(linear->A, "game.A", out);
    check_numbers(linear->c, "game.c", out);
  } else if (const auto* congestion = std::get_if<CongestionGame>(&game.model())) {
    if (congestion->beta.size() != congestion->alpha.size())
      out.push_back({"game.beta", fmt::format("needs {} entries like alpha, got {}",
                                              congestion->alpha.size(), congestion->beta.size())});
    else if (!(congestion->beta.array() >= 0.0).all())
      out.push_back({"game.beta", "entries must be >= 0 (congestion lowers payoffs)"});
    check_numbers(congestion->alpha, "game.alpha", out);
    check_numbers(congestion->beta, "game.beta", out);
    if (!(congestion->exponent >= 1.0 && congestion->exponent <= kMaxMagnitude))
      out.push_back({"game.exponent", fmt::format("must be >= 1 so that DF stays bounded, got {}",
                                                  congestion->exponent)});
  } else if (!std::get<CallableGame>(game.model()).F) {
    out.push_back({"game", "the payoff function is missing"});
  }
  const Index n = game.size();
  if (out.size() == before && (n < 2 || n > kMaxStrategies))
    out.push_back(
        {size_key(game), fmt::format("a game needs at least 2 strategies and at most {}, got {}",
                                     kMaxStrategies, n)});
  return out.size() == before;
}

void check_delays(const Delays& delays, Index n, Violations& out) {
  const Matrix& d = delays.d;
  if (d.rows() != n || d.cols() != n) {
    out.push_back({"delays.d", fmt::format("must be {} x {} (one row and column per strategy), "
                                           "got {} x {}",
                                           n, n, d.rows(), d.cols())});
    return;
  }
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) {
      const std::string key = fmt::format("delays.d[{}][{}]", j, i);
      if (!std::isfinite(d(j, i)) || d(j, i) > kMaxMagnitude)
        out.push_back({key, fmt::format("must be a finite number, got {}", d(j, i))});
      else if (d(j, i) < 0.0)
        out.push_back({key, fmt::format("entries must be >= 0, got {}", d(j, i))});
      else if (i == j && d(j, i) != 0.0)
        out.push_back({key, "the diagonal must be 0 (staying takes no time)"});
    }
}

void check_initial(const Vector& x, Index n, Violations& out) {
  if (x.size() != n)
    out.push_back(
        {"initial.x", fmt::format("needs {} entries (one per strategy), got {}", n, x.size())});
  else if (!x.allFinite())
    out.push_back({"initial.x", "entries must be finite"});
  else if (!(x.array() >= 0.0).all())
    out.push_back({"initial.x", "entries must be >= 0"});
  else if (!(std::abs(x.sum() - 1.0) <= 1e-9))
    out.push_back({"initial.x", fmt::format("must lie on the simplex (sum to 1 within 1e-9), "
                                            "sums to {}",
                                            x.sum())});
}

void check_time(const TimeSpec& time, Violations& out) {
  const std::size_t before = out.size();
  RangeCheck range("time", out);
  range.positive("horizon", time.horizon);
  range.positive("output_step", time.output_step);
  if (out.size() == before && time.output_step > time.horizon)
    out.push_back({"time.output_step", "must not exceed time.horizon"});
}

}  // namespace

void check_problem_structure(const Problem& problem, Violations& out) {
  if (!check_game(problem.game, out)) return;
  const Index n = problem.strategies();
  std::visit([&](const auto& m) { check_ranges(m, "protocol", out); }, problem.protocol.model());
  check_delays(problem.delays, n, out);
  check_initial(problem.x0, n, out);
  check_rate_spec(problem.rate, out);
  check_time(problem.time, out);
}

}  // namespace popsim
