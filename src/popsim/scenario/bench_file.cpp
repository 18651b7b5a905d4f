// Bench files (docs/tuning.md, "Bench files"): top-level keys, [thresholds], [agents], then
// [[games]] and [[policies]] arrays of tables, read in file order.
#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "input_file.hpp"
#include "popsim/analysis/problem_check.hpp"
#include "popsim/core/error.hpp"
#include "popsim/scenario/bench_file.hpp"
#include "popsim/scenario/document.hpp"
#include "popsim/tuning/fixed_oracle.hpp"
#include "rate_reader.hpp"
#include "toml_section.hpp"

namespace popsim {
namespace {

using detail::TomlSection;
using detail::TomlSource;

// Per-game settings the bench imposes on a game's scenario file (absent: the file's own).
struct GridOverrides {
  std::optional<double> horizon, output_step, meanfield_step, control_step;
};

// The value of `key` when given (it must be > 0), else the fallback.
std::optional<double> optional_positive(TomlSection& s, const std::string& key,
                                        std::optional<double> fallback) {
  const auto v = s.optional_positive(key);
  return v ? v : fallback;
}

GridOverrides read_grid(TomlSection& s, const GridOverrides& fallback) {
  return {optional_positive(s, "horizon", fallback.horizon),
          optional_positive(s, "output_step", fallback.output_step),
          optional_positive(s, "meanfield_step", fallback.meanfield_step),
          optional_positive(s, "control_step", fallback.control_step)};
}

BenchThresholds read_thresholds(TomlSection s) {
  BenchThresholds th;
  th.distance = s.positive("distance", th.distance);
  th.transit = s.positive("transit", th.transit);
  s.reject_unread("distance, transit");
  return th;
}

BenchAgents read_agents(TomlSection s, GridOverrides& grid) {
  BenchAgents agents;
  const long long N = s.integer("N", static_cast<long long>(agents.N));
  s.require(N >= 1 && N <= 1'000'000'000'000, "N", fmt::format("must be in [1, 10^12], got {}", N));
  agents.N = static_cast<Count>(N);
  const long long replicates = s.integer("replicates", agents.replicates);
  s.require(replicates >= 0 && replicates <= 100000, "replicates",
            fmt::format("must be in [0, 100000] (0: no agents), got {}", replicates));
  agents.replicates = static_cast<int>(replicates);
  agents.enabled = replicates > 0;
  const long long seed = s.integer("seed", 1);
  s.require(seed >= 0, "seed", fmt::format("must be >= 0, got {}", seed));
  agents.seed = static_cast<std::uint64_t>(seed);
  grid.control_step = optional_positive(s, "control_step", grid.control_step);
  if (const auto method = s.optional_string("method")) {
    agents.method = method_named(*method);
    if (!agents.method)
      s.fail("method",
             fmt::format("unknown method '{}' (allowed: {})", *method, kAgentMethodNames));
  }
  s.reject_unread("N, replicates, seed, control_step, method");
  return agents;
}

std::vector<Override> overrides_for(const GridOverrides& grid, const BenchAgents& agents) {
  std::vector<Override> out;
  const auto add = [&](const char* key, std::optional<double> v) {
    if (v) out.push_back({key, fmt::format("{:e}", *v)});
  };
  add("time.horizon", grid.horizon);
  add("time.output_step", grid.output_step);
  add("meanfield.step", grid.meanfield_step);
  add("agents.control_step", grid.control_step);
  out.push_back({"agents.N", std::to_string(agents.N)});
  out.push_back({"agents.seed", std::to_string(agents.seed)});
  if (agents.method)
    out.push_back({"agents.method", fmt::format("\"{}\"", method_name(*agents.method))});
  return out;
}

// Each element of the array `key` of `root` as a section "key[i]".
template <class Visit>
void for_each_table(const toml::table& root, const std::string& key, const TomlSource& source,
                    Visit&& visit) {
  const toml::array* array = root[key].as_array();
  if (array == nullptr || array->empty() || !array->is_array_of_tables())
    throw InputError(InputLocation{source.file, static_cast<long>(root.source().begin.line), key},
                     fmt::format("needs one or more [[{}]] tables", key));
  for (std::size_t i = 0; i < array->size(); ++i)
    visit(TomlSection((*array)[i].as_table(), fmt::format("{}[{}]", key, i + 1), source));
}

struct GameEntry {
  Scenario scenario;  // the game's file with the bench's grid, agents and own overrides
  // Population p's instance of each policy runs at rate_scale[p] times the policy's rates.
  std::vector<double> rate_scale;
};

// `set = ["key=value", ...]`: overrides of the game's file, as --set on the command line.
std::vector<Override> game_overrides(TomlSection& s) {
  std::vector<Override> out;
  if (!s.has("set")) return out;
  s.claim("set");
  const toml::array* array = (*s.table())["set"].as_array();
  const auto bad = [&] { s.fail("set", "must be an array of \"key=value\" strings"); };
  if (array == nullptr) bad();
  for (const toml::node& element : *array) {
    const auto* text = element.as_string();
    if (text == nullptr) bad();
    const std::string& entry = text->get();
    const auto equals = entry.find('=');
    if (equals == std::string::npos || equals == 0)
      s.fail("set", fmt::format("expected \"key=value\", got '{}'", entry));
    out.push_back({entry.substr(0, equals), entry.substr(equals + 1)});
  }
  return out;
}

// `rate_scale = [f_1, ..., f_P]`, one factor > 0 per population (default all 1).
std::vector<double> read_rate_scale(TomlSection& s, const Scenario& scenario) {
  const auto count = static_cast<std::size_t>(scenario.population_count());
  const std::optional<Vector> given = s.vector("rate_scale");
  if (!given) return std::vector<double>(count, 1.0);
  s.require(static_cast<std::size_t>(given->size()) == count, "rate_scale",
            fmt::format("needs one factor per population ({}), got {}", count, given->size()));
  s.require(
      !scenario.shared_rate, "rate_scale",
      "does not apply to a game with a [shared_rate] (its populations' kappa set the ratios)");
  for (const double f : *given)
    s.require(f > 0.0 && std::isfinite(f), "rate_scale",
              fmt::format("factors must be > 0, got {}", f));
  return {given->begin(), given->end()};
}

std::vector<GameEntry> read_games(const toml::table& root, const TomlSource& source,
                                  const GridOverrides& grid, const BenchAgents& agents) {
  std::vector<GameEntry> games;
  const std::filesystem::path base = std::filesystem::path(source.file).parent_path();
  for_each_table(root, "games", source, [&](TomlSection s) {
    const auto file = s.optional_string("file");
    if (!file) s.fail("file", "is required: the game's scenario file, relative to the bench file");
    const GridOverrides mine = read_grid(s, grid);
    const std::optional<std::string> name = s.optional_string("name");
    ScenarioDocument document = ScenarioDocument::from_file((base / *file).string());
    document.set(game_overrides(s));
    document.set(overrides_for(mine, agents));
    GameEntry entry{document.scenario(Uses::kMeanfield | Uses::kAgents), {}};
    if (name) entry.scenario.name = *name;
    entry.rate_scale = read_rate_scale(s, entry.scenario);
    s.reject_unread(
        "file, name, set, rate_scale, horizon, output_step, meanfield_step, control_step");
    games.push_back(std::move(entry));
    for (std::size_t k = 0; k + 1 < games.size(); ++k)
      s.require(
          games[k].scenario.name != games.back().scenario.name, "file",
          fmt::format("two games are named '{}' (scenario name)", games.back().scenario.name));
  });
  return games;
}

// The policy's parameters and their fit to the game, reported against the [[policies]] table:
// every violation of a rate problem is keyed rate.<key>.
void check_policy(const Problem& problem, TomlSection& section) {
  Violations problems;
  check_problem(problem, problems);
  if (problems.empty()) return;
  const Violation& first = problems.front();
  const std::string prefix = "rate.";
  if (first.key.rfind(prefix, 0) == 0) section.fail(first.key.substr(prefix.size()), first.message);
  throw InputError(InputLocation{"", 0, first.key}, first.message);
}

// The [[policies]] entry of the fixed-oracle: its search interval.
OracleSearch read_oracle(TomlSection s) {
  OracleSearch search;
  s.claim("policy");
  s.claim("name");
  search.lambda_max = s.positive("lambda", search.lambda_max);
  search.lambda_min = s.positive("lambda_min", search.lambda_min);
  s.require(search.lambda_min < search.lambda_max, "lambda_min",
            fmt::format("must be below lambda ({}), got {}", search.lambda_max, search.lambda_min));
  s.reject_unread("name, policy, lambda, lambda_min");
  return search;
}

}  // namespace

BenchSpec load_bench(const std::string& path) {
  const std::string text = detail::read_input_file(path, "bench");
  toml::table table;
  try {
    table = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(InputLocation{path, static_cast<long>(e.source().begin.line), ""},
                     fmt::format("not valid TOML: {}", e.description()));
  }
  const detail::KeyLines lines = detail::key_lines(table);
  const TomlSource source{path, {}, nullptr, &lines};
  toml::table top = table;  // the arrays of tables are read separately
  top.erase("games");
  top.erase("policies");
  TomlSection root(&top, "", source);

  BenchSpec spec;
  spec.source = path;
  spec.name = root.string("name", std::filesystem::path(path).stem().string());
  GridOverrides grid = read_grid(root, {});
  spec.thresholds = read_thresholds(root.section("thresholds"));
  spec.agents = read_agents(root.section("agents"), grid);
  root.reject_unread(
      "name, horizon, output_step, meanfield_step, control_step, [thresholds], [agents], "
      "[[games]], "
      "[[policies]]");

  const std::vector<GameEntry> games = read_games(table, source, grid, spec.agents);
  std::vector<std::pair<std::string, TomlSection>> policies;
  for_each_table(table, "policies", source, [&](TomlSection s) {
    const auto name = s.optional_string("name");
    if (!name || name->empty()) s.fail("name", "is required: the policy's label in the tables");
    for (const auto& [other, unused] : policies)
      s.require(other != *name, "name", fmt::format("two policies are named '{}'", *name));
    policies.emplace_back(*name, s);
  });
  for (const GameEntry& game : games) spec.games.push_back(game.scenario.name);
  for (auto& [name, section] : policies) spec.policies.push_back(name);
  for (const GameEntry& game : games)
    for (auto& [name, section] : policies) {
      BenchCase c{game.scenario.name, name, game.scenario, game.scenario.meanfield,
                  game.scenario.agents};
      // The policy sets the game's shared rate when it has one (each population revising at
      // kappa_p lambda, so the rates keep their ratios), else governs every population, each
      // with its own instance at rate_scale[p] times the policy's rates.
      TomlSection probe = section;
      if (probe.string("policy", "") == "fixed-oracle") {
        c.oracle = read_oracle(section);
        c.oracle->rate_scale = game.rate_scale;
        const double placeholder = c.oracle->lambda_max;  // run_bench sets the search's rate
        spec.cases.push_back(with_fixed_rate(std::move(c), placeholder));
        continue;
      }
      const RateSpec rate = detail::read_rate_section(section);
      if (c.problem.shared_rate)
        c.problem.shared_rate = rate;
      else
        for (std::size_t p = 0; p < c.problem.populations.size(); ++p)
          c.problem.populations[p].rate = scaled_rates(rate, game.rate_scale[p]);
      check_policy(c.problem, section);
      spec.cases.push_back(std::move(c));
    }
  return spec;
}

}  // namespace popsim
