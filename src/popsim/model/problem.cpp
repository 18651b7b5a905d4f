#include "popsim/model/problem.hpp"
#include "popsim/model/transit_residual.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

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

void check_delays(const Delays& delays, Index n, const std::string& prefix, Violations& out) {
  const Matrix& d = delays.d;
  if (d.rows() != n || d.cols() != n) {
    out.push_back(
        {prefix + "delays.d", fmt::format("must be {} x {} (one row and column per strategy), "
                                          "got {} x {}",
                                          n, n, d.rows(), d.cols())});
    return;
  }
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) {
      const std::string key = fmt::format("{}delays.d[{}][{}]", prefix, j, i);
      if (!std::isfinite(d(j, i)) || d(j, i) > kMaxMagnitude)
        out.push_back({key, fmt::format("must be a finite number, got {}", d(j, i))});
      else if (d(j, i) < 0.0)
        out.push_back({key, fmt::format("entries must be >= 0, got {}", d(j, i))});
      else if (i == j && d(j, i) != 0.0)
        out.push_back({key, "the diagonal must be 0 (staying takes no time)"});
    }
  if (!delays.forbidden.empty() && delays.forbidden.size() != static_cast<std::size_t>(n * n))
    out.push_back(
        {prefix + "delays.forbidden", fmt::format("the mask must have {} x {} entries", n, n)});
  check_transit_law(delays.law, prefix + "delays.", out);
  for (std::size_t k = 0; k < delays.pair_laws.size(); ++k) {
    const PairLaw& pair = delays.pair_laws[k];
    const std::string key = fmt::format("{}delays.pair[{}].", prefix, k + 1);
    if (pair.from < 0 || pair.from >= n || pair.to < 0 || pair.to >= n || pair.from == pair.to)
      out.push_back({key + "from", fmt::format("a pair needs two different strategies in 0..{}, "
                                               "got {} -> {}",
                                               n - 1, pair.from, pair.to)});
    for (std::size_t m = 0; m < k; ++m)
      if (delays.pair_laws[m].from == pair.from && delays.pair_laws[m].to == pair.to)
        out.push_back({key + "from", fmt::format("the pair {} -> {} is already given as "
                                                 "delays.pair[{}]",
                                                 pair.from, pair.to, m + 1)});
    check_transit_law(pair.law, key, out);
  }
}

// initial.y_arrival, once initial.y and the delays are valid: one time per strategy, > 0 where
// someone is on the road to it and within the longest trip into it.
void check_arrivals(const Population& population, Index n, const std::string& prefix,
                    Violations& out) {
  const Vector& t = population.y_arrival;
  if (t.size() == 0) return;
  const std::string key = prefix + "initial.y_arrival";
  if (t.size() != n) {
    out.push_back({key, fmt::format("needs {} entries (the arrival time of the agents in transit "
                                    "to each strategy), got {}",
                                    n, t.size())});
    return;
  }
  for (Index i = 0; i < n; ++i) {
    const std::string entry = fmt::format("{}[{}]", key, i);
    const double yi = population.y0[i];
    if (!std::isfinite(t[i])) {
      out.push_back({entry, "must be a finite time"});
    } else if (t[i] < 0.0 || (yi > 0.0 && !(t[i] > 0.0))) {
      out.push_back({entry, fmt::format("is {}, but an arrival time must be > 0 (agents arriving "
                                        "at t = 0 are in the game: count them in initial.x)",
                                        t[i])});
    } else if (yi > 0.0 && t[i] > longest_reach_into(population.delays, i)) {
      out.push_back({entry, fmt::format("is {}, beyond the longest trip into strategy {} ({}, "
                                        "the largest reach of its moves; for an unbounded law "
                                        "its {} quantile): nobody on the road to it arrives "
                                        "that late",
                                        t[i], i, longest_reach_into(population.delays, i),
                                        Delays::kReachQuantile)});
    }
  }
}

void check_initial(const Population& population, Index n, const std::string& prefix,
                   bool delays_valid, Violations& out) {
  const Vector& x = population.x0;
  const Vector& y = population.y0;
  const std::string key = prefix + "initial.x";
  const std::size_t before = out.size();
  if (x.size() != n)
    out.push_back({key, fmt::format("needs {} entries (one per strategy), got {}", n, x.size())});
  else if (!x.allFinite())
    out.push_back({key, "entries must be finite"});
  else if (!(x.array() >= 0.0).all())
    out.push_back({key, "entries must be >= 0"});
  if (y.size() == 0) {
    if (population.y_arrival.size() > 0)
      out.push_back({prefix + "initial.y_arrival",
                     "needs initial.y (the shares in transit that arrive at these times)"});
    if (out.size() == before && !(std::abs(x.sum() - 1.0) <= 1e-9))
      out.push_back({key, fmt::format("must lie on the simplex (sum to 1 within 1e-9), "
                                      "sums to {}",
                                      x.sum())});
    return;
  }
  const std::string y_key = prefix + "initial.y";
  if (y.size() != n)
    out.push_back({y_key, fmt::format("needs {} entries (the shares in transit to each "
                                      "strategy), got {}",
                                      n, y.size())});
  else if (!y.allFinite())
    out.push_back({y_key, "entries must be finite"});
  else if (!(y.array() >= 0.0).all())
    out.push_back({y_key, "entries must be >= 0"});
  if (out.size() != before) return;
  if (!(std::abs(x.sum() + y.sum() - 1.0) <= 1e-9))
    out.push_back({y_key, fmt::format("initial.x and initial.y together must sum to 1 (within "
                                      "1e-9): everyone is in the game or on the road; they sum "
                                      "to {} + {} = {}",
                                      x.sum(), y.sum(), x.sum() + y.sum())});
  if (!delays_valid) return;  // check_delays reports it
  for (Index i = 0; i < n; ++i)
    if (y[i] > 0.0 && transit_origins(population.delays, i).empty())
      out.push_back({fmt::format("{}[{}]", y_key, i),
                     fmt::format("is {}, but no allowed move into strategy {} has a positive "
                                 "delay: nobody can be on the road to it",
                                 y[i], i)});
  if (out.size() == before) check_arrivals(population, n, prefix, out);
}

void check_time(const TimeSpec& time, Violations& out) {
  const std::size_t before = out.size();
  RangeCheck range("time", out);
  range.positive("horizon", time.horizon);
  range.positive("output_step", time.output_step);
  if (out.size() == before && time.output_step > time.horizon)
    out.push_back({"time.output_step", "must not exceed time.horizon"});
}

// The populations' sizes against the game (the blocks must cover its strategies, or each
// population must have all of them when they share it) and their masses.
bool check_populations(const Problem& problem, Violations& out) {
  const std::size_t before = out.size();
  if (problem.populations.empty()) {
    out.push_back({"population", "a problem needs at least one population"});
    return false;
  }
  double masses = 0.0;
  Index strategies = 0;
  for (int p = 0; p < problem.population_count(); ++p) {
    const Population& population = problem.populations[static_cast<std::size_t>(p)];
    const std::string prefix = population_prefix(problem, p);
    if (problem.size_of(p) < 1)
      out.push_back(
          {prefix + "strategies",
           fmt::format("a population needs at least one strategy, got {}", problem.size_of(p))});
    if (!(population.mass > 0.0 && population.mass <= 1.0))
      out.push_back(
          {prefix + "mass", fmt::format("must satisfy 0 < mass <= 1, got {}", population.mass)});
    if (!(population.kappa > 0.0 && std::isfinite(population.kappa)))
      out.push_back({prefix + "kappa", fmt::format("must be > 0, got {}", population.kappa)});
    masses += population.mass;
    strategies += problem.size_of(p);
  }
  if (out.size() == before && !(std::abs(masses - 1.0) <= 1e-9))
    out.push_back({population_prefix(problem, 0) + "mass",
                   fmt::format("the populations' masses must sum to 1, they sum to {}", masses)});
  const Index n = problem.game.size();
  if (problem.coupling == Coupling::kBlocks && out.size() == before && strategies != n)
    out.push_back({population_prefix(problem, 0) + "strategies",
                   fmt::format("the populations have {} strategies in all; the game has {} (one "
                               "block of strategies per population)",
                               strategies, n)});
  if (problem.coupling == Coupling::kShared)
    for (int p = 0; p < problem.population_count(); ++p)
      if (problem.size_of(p) != n)
        out.push_back({population_prefix(problem, p) + "strategies",
                       fmt::format("populations sharing the game need its {} strategies, got {}", n,
                                   problem.size_of(p))});
  return out.size() == before;
}

void check_population(const Problem& problem, int p, Violations& out) {
  const Population& population = problem.populations[static_cast<std::size_t>(p)];
  const std::string prefix = population_prefix(problem, p);
  std::visit([&](const auto& m) { check_ranges(m, prefix + "protocol", out); },
             population.protocol.model());
  const std::size_t before_delays = out.size();
  check_delays(population.delays, problem.size_of(p), prefix, out);
  check_initial(population, problem.size_of(p), prefix, out.size() == before_delays, out);
  check_rate_spec(population.rate, prefix + "rate", out);
}

// A callable game shared by P classes: F of the aggregate, the same for every class; DF(x) is
// the game's Jacobian at the aggregate tiled P x P.
Game shared_callable(const CallableGame& game, Index P) {
  const Index n = game.size();
  const auto aggregate = [n, P](const Vector& x) {
    Vector sum = Vector::Zero(n);
    for (Index q = 0; q < P; ++q) sum += x.segment(q * n, n);
    return sum;
  };
  auto payoff = [game, aggregate, n, P](const Vector& x, Vector& p) {
    Vector shared(n);
    game.payoff(aggregate(x), shared);
    for (Index q = 0; q < P; ++q) p.segment(q * n, n) = shared;
  };
  auto jacobian = [game, aggregate, n, P](const Vector& x) {
    const Matrix J = game.jacobian(aggregate(x));
    Matrix tiled(n * P, n * P);
    for (Index q = 0; q < P; ++q)
      for (Index r = 0; r < P; ++r) tiled.block(q * n, r * n, n, n) = J;
    return tiled;
  };
  return Game::callable(n * P, std::move(payoff), std::move(jacobian));
}

}  // namespace

Index Problem::size_of(int population) const {
  const Index given = populations[static_cast<std::size_t>(population)].strategies;
  return given != 0 ? given : game.size();
}

Layout Problem::layout() const {
  std::vector<Index> sizes;
  for (int q = 0; q < population_count(); ++q) sizes.push_back(size_of(q));
  return Layout(sizes);
}

Index Problem::strategies() const {
  if (coupling == Coupling::kBlocks) return game.size();
  return game.size() * static_cast<Index>(populations.size());
}

std::string population_prefix(const Problem& problem, int population) {
  if (problem.populations.size() == 1 && problem.populations.front().name.empty()) return "";
  return fmt::format("population[{}].", population + 1);
}

Game flat_game(const Problem& problem) {
  if (problem.coupling == Coupling::kBlocks || problem.populations.size() == 1) return problem.game;
  const Index n = problem.game.size();
  const Index P = static_cast<Index>(problem.populations.size());
  if (const auto* linear = std::get_if<LinearGame>(&problem.game.model())) {
    Matrix A(n * P, n * P);
    Vector c(n * P);
    for (Index p = 0; p < P; ++p) {
      c.segment(p * n, n) = linear->c;
      for (Index q = 0; q < P; ++q) A.block(p * n, q * n, n, n) = linear->A;
    }
    return Game::matrix(std::move(A), std::move(c));
  }
  if (const auto* callable = std::get_if<CallableGame>(&problem.game.model()))
    return shared_callable(*callable, P);
  const auto& congestion = std::get<CongestionGame>(problem.game.model());
  Vector alpha(n * P), beta(n * P);
  std::vector<Index> resource(static_cast<std::size_t>(n * P));
  for (Index p = 0; p < P; ++p)
    for (Index i = 0; i < n; ++i) {
      alpha[p * n + i] = congestion.alpha[i];
      beta[p * n + i] = congestion.beta[i];
      resource[static_cast<std::size_t>(p * n + i)] = congestion.resource_of(i);
    }
  return Game::congestion(std::move(alpha), std::move(beta), congestion.exponent,
                          std::move(resource));
}

Delays flat_delays(const Problem& problem) {
  if (problem.populations.size() == 1) return problem.populations.front().delays;
  const Layout layout = problem.layout();
  const Index n = layout.strategies();
  Delays flat = Delays::matrix(Matrix::Zero(n, n));
  flat.forbidden.assign(static_cast<std::size_t>(n * n), 1);
  for (int p = 0; p < layout.populations(); ++p) {
    const Block& b = layout.block(p);
    const Delays& own = problem.populations[static_cast<std::size_t>(p)].delays;
    flat.d.block(b.offset, b.offset, b.size, b.size) = own.d;
    for (Index j = 0; j < b.size; ++j)
      for (Index i = 0; i < b.size; ++i) {
        flat.forbidden[static_cast<std::size_t>((b.offset + j) * n + b.offset + i)] =
            own.allowed(j, i) ? 0 : 1;
        // Each population's laws become overrides of the flat pairs (the flat default: fixed).
        if (i != j && !own.law_of(j, i).is_fixed())
          flat.pair_laws.push_back({b.offset + j, b.offset + i, own.law_of(j, i)});
      }
  }
  return flat;
}

Vector flat_initial_state(const Problem& problem) {
  if (problem.populations.size() == 1) return problem.populations.front().x0;
  const Layout layout = problem.layout();
  Vector x(layout.strategies());
  for (int p = 0; p < layout.populations(); ++p) {
    const Population& population = problem.populations[static_cast<std::size_t>(p)];
    x.segment(layout.block(p).offset, layout.block(p).size) = population.mass * population.x0;
  }
  return x;
}

namespace {

// A per-population vector (`member`, empty: zeros) laid out block by block on the flat
// strategies, times the population's mass when `by_mass`.
Vector flat_blocks(const Problem& problem, Vector Population::*member, bool by_mass) {
  const Layout layout = problem.layout();
  Vector flat = Vector::Zero(layout.strategies());
  for (int p = 0; p < layout.populations(); ++p) {
    const Population& population = problem.populations[static_cast<std::size_t>(p)];
    const Vector& own = population.*member;
    if (own.size() > 0)
      flat.segment(layout.block(p).offset, layout.block(p).size) =
          (by_mass ? population.mass : 1.0) * own;
  }
  return flat;
}

}  // namespace

Vector flat_initial_transit(const Problem& problem) {
  return flat_blocks(problem, &Population::y0, true);
}

Vector flat_initial_arrival(const Problem& problem) {
  return flat_blocks(problem, &Population::y_arrival, false);
}

bool starts_in_transit(const Problem& problem) {
  for (const Population& population : problem.populations)
    if (population.y0.size() > 0 && (population.y0.array() > 0.0).any()) return true;
  return false;
}

void check_problem_structure(const Problem& problem, Violations& out) {
  if (!check_game(problem.game, out)) return;
  if (!check_populations(problem, out)) return;
  for (int p = 0; p < problem.population_count(); ++p) check_population(problem, p, out);
  if (problem.shared_rate) check_rate_spec(*problem.shared_rate, "rate", out);
  check_time(problem.time, out);
}

}  // namespace popsim
