// The scenario file (TOML) -> Scenario. Each section is read by one function below; reading
// checks what only the file has (syntax, types, kinds, unknown keys, and the parameters of a kind
// that the reader turns into a matrix: rps's a and b, a delay scale), and records the line of
// every key so that check_scenario's key paths become file lines (ScenarioOrigin).
#include "popsim/scenario/document.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <filesystem>

#include "input_file.hpp"
#include "overrides.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/registry.hpp"
#include "rate_reader.hpp"
#include "toml_fields.hpp"
#include "toml_section.hpp"
#include "toml_writer.hpp"
#include "transit_reader.hpp"

namespace popsim {

struct ScenarioDocument::Content {
  toml::table table;
  std::string source;
  // The lines of the file as parsed: copies of `table` lose them (toml++ copies no positions).
  std::shared_ptr<const detail::KeyLines> lines;
  detail::OverrideLog log;  // the keys given with --set, and the notes of kind changes
};

namespace {

using detail::TomlSection;

// Congestion with one row of alpha and beta per population: the flat game of every
// population's strategies, strategy i of each on task i.
Game read_shared_tasks(TomlSection& s) {
  const auto alpha = s.matrix("alpha");
  const auto beta = s.matrix("beta");
  if (!alpha) s.fail("alpha", "is required for kind = \"congestion\": one row per population");
  if (!beta) s.fail("beta", "is required for kind = \"congestion\": one row per population");
  s.require(alpha->rows() == beta->rows() && alpha->cols() == beta->cols(), "beta",
            fmt::format("must have the shape of alpha ({} x {}), got {} x {}", alpha->rows(),
                        alpha->cols(), beta->rows(), beta->cols()));
  const double exponent = s.number("exponent", 1.0);
  s.reject_unread("kind, alpha, beta, exponent, coupling");
  const Index tasks = alpha->cols(), P = alpha->rows();
  Vector a(P * tasks), b(P * tasks);
  std::vector<Index> resource;
  for (Index p = 0; p < P; ++p)
    for (Index i = 0; i < tasks; ++i) {
      a[p * tasks + i] = (*alpha)(p, i);
      b[p * tasks + i] = (*beta)(p, i);
      resource.push_back(i);
    }
  return Game::congestion(std::move(a), std::move(b), exponent, std::move(resource));
}

Game read_game(TomlSection s, std::optional<std::string>& coupling) {
  if (!s.present())
    throw InputError(
        s.where(), "the [game] section is required (kind = \"rps\" | \"matrix\" | \"congestion\")");
  const auto kind = s.optional_string("kind");
  if (!kind) s.fail("kind", "is required: \"rps\", \"matrix\" or \"congestion\"");
  coupling = s.optional_string("coupling");
  if (coupling && *coupling != "shared" && *coupling != "blocks")
    s.fail("coupling", fmt::format("unknown coupling '{}' (allowed: shared, blocks)", *coupling));
  if (*kind == "rps") {
    const double a = s.positive("a", 1.0);
    const double b = s.positive("b", 2.0);
    s.reject_unread("kind, a, b, coupling");
    return Game::rps(a, b);
  }
  if (*kind == "matrix") {
    const auto A = s.matrix("A");
    if (!A) s.fail("A", "is required for kind = \"matrix\": an n x n array of rows");
    const Vector c = s.vector("c").value_or(Vector::Zero(A->rows()));
    s.reject_unread("kind, A, c, coupling");
    return Game::matrix(*A, c);
  }
  if (*kind == "congestion") {
    // One row of alpha and beta per population: the populations share the tasks, each at its
    // own costs (strategy i of every population is task i).
    if (s.holds_rows("alpha") || s.holds_rows("beta")) return read_shared_tasks(s);
    const auto alpha = s.vector("alpha");
    const auto beta = s.vector("beta");
    if (!alpha) s.fail("alpha", "is required for kind = \"congestion\": one number per strategy");
    if (!beta) s.fail("beta", "is required for kind = \"congestion\": one number per strategy");
    const double exponent = s.number("exponent", 1.0);
    s.reject_unread("kind, alpha, beta, exponent, coupling");
    return Game::congestion(*alpha, *beta, exponent);
  }
  s.fail("kind", fmt::format("unknown game '{}' (allowed: rps, matrix, congestion)", *kind));
}

Protocol read_protocol(TomlSection s) {
  const std::string kind = s.string("kind", "smith");
  std::optional<Protocol> protocol = protocol_named(kind);
  if (!protocol)
    s.fail("kind", fmt::format("unknown protocol '{}' (allowed: {})", kind, protocol_names()));
  std::visit([&](auto& m) { detail::read_described(s, m, "kind"); }, protocol->model());
  return *protocol;
}

// The kinds other than "matrix" give the delay matrix through one key; check_scenario's key
// path <prefix>delays.d is reported against that key (an alias). The transit-time keys (laws,
// overrides, forbidden moves) go with every kind.
Delays read_delays(TomlSection s, Index n, ScenarioOrigin& origin, const std::string& prefix) {
  const std::string kind = s.string("kind", "abs_diff");
  const auto alias = [&](const char* key) {
    origin.aliases[prefix + "delays.d"] = s.prefix() + "." + std::string(key);
  };
  const auto finish = [&](Delays delays, const std::string& keys) {
    detail::read_transit(s, n, delays);
    s.reject_unread(keys + ", " + detail::kTransitKeys);
    return delays;
  };
  if (kind == "abs_diff") {
    const double scale = s.non_negative("scale", 1.0);
    alias("scale");
    return finish(Delays::abs_diff(n, scale), "kind, scale");
  }
  if (kind == "uniform") {
    const double value = s.non_negative("value", 1.0);
    alias("value");
    return finish(Delays::uniform(n, value), "kind, value");
  }
  if (kind == "none") {
    alias("kind");
    return finish(Delays::none(n), "kind");
  }
  if (kind == "matrix") {
    const auto d = s.matrix("d");
    if (!d) s.fail("d", "is required for kind = \"matrix\": d[j][i] = transit time j -> i");
    return finish(Delays::matrix(*d), "kind, d");
  }
  s.fail("kind",
         fmt::format("unknown delays '{}' (allowed: abs_diff, uniform, none, matrix)", kind));
}

// Sets x0, y0 (the shares in transit) and y_arrival (their arrival times); the last two empty
// when not given.
void read_initial(TomlSection s, Index n, Population& p) {
  p.x0 = s.vector("x").value_or(Vector::Constant(n, 1.0 / static_cast<double>(n)));
  p.y0 = s.vector("y").value_or(Vector());
  p.y_arrival = s.vector("y_arrival").value_or(Vector());
  s.reject_unread("x, y, y_arrival");
}

TimeSpec read_time(TomlSection s) {
  TimeSpec time;
  time.horizon = s.number("horizon", time.horizon);
  time.output_step = s.number("output_step", time.output_step);
  s.reject_unread("horizon, output_step");
  return time;
}

AgentSpec read_agents(TomlSection s) {
  AgentSpec a;
  a.N = s.integer("N", a.N);
  const long long seed = s.integer("seed", static_cast<long long>(a.seed));
  s.require(seed >= 0, "seed", "must be >= 0");
  a.seed = static_cast<std::uint64_t>(seed);
  const std::string method = s.string("method", std::string(method_name(a.method)));
  const std::optional<AgentMethod> chosen = method_named(method);
  if (!chosen)
    s.fail("method", fmt::format("unknown method '{}' (allowed: {})", method, kAgentMethodNames));
  a.method = *chosen;
  a.tau = s.number("tau", a.tau);
  a.control_step = s.number("control_step", a.control_step);
  s.reject_unread("N, seed, method, tau, control_step");
  return a;
}

// A whole number that fits an int (replicate counts); larger ones are errors here, smaller
// ones check_scenario's.
int read_count(TomlSection& s, const std::string& key, int fallback) {
  const long long value = s.integer(key, fallback);
  s.require(value >= std::numeric_limits<int>::min() && value <= std::numeric_limits<int>::max(),
            key, fmt::format("must be in 1..10^7, got {}", value));
  return static_cast<int>(value);
}

EnsembleSpec read_ensemble(TomlSection s) {
  EnsembleSpec e;
  e.present = s.present();
  e.replicates = read_count(s, "replicates", e.replicates);
  s.reject_unread("replicates");
  return e;
}

ValidateSpec read_validate(TomlSection s) {
  ValidateSpec v;
  v.present = s.present();
  if (auto sizes = s.integers("N")) v.N.assign(sizes->begin(), sizes->end());
  v.replicates = read_count(s, "replicates", v.replicates);
  s.reject_unread("N, replicates");
  return v;
}

// A population's section: its own table (population.<key>) when it has one, else the file's.
TomlSection own_or_file(TomlSection& population, TomlSection& root, const std::string& key,
                        ScenarioOrigin& origin) {
  if (population.has(key)) return population.section(key);
  origin.aliases[population.prefix() + "." + key] = key;
  return root.section(key);
}

// The populations of the file's [[population]] tables (none: one population of the file's
// sections); sets the coupling, and agents.N when the populations are given as agent counts.
void read_populations(TomlSection& root, const toml::table& table, const detail::TomlSource& source,
                      const std::optional<std::string>& coupling, Scenario& sc) {
  const toml::node* node = table.get("population");
  root.claim("population");
  const bool shared_rate = table.get("shared_rate") != nullptr;
  if (shared_rate)
    root.require(!root.has("rate"), "rate",
                 "[shared_rate] sets every population's rate; remove [rate] (each population's "
                 "kappa sets its multiple of the shared rate)");
  const toml::array* array = node != nullptr ? node->as_array() : nullptr;
  if (node != nullptr && (array == nullptr || array->empty() || !array->is_array_of_tables()))
    root.fail("population", "expected one or more [[population]] tables");
  const Index n = sc.game.size();
  if (array == nullptr) {
    Population& p = sc.populations.front();
    p.protocol = read_protocol(root.section("protocol"));
    p.delays = read_delays(root.section("delays"), n, sc.origin, "");
    read_initial(root.section("initial"), n, p);
    p.rate = detail::read_rate_section(root.section("rate"));
    return;
  }
  const bool shared_tasks = sc.game.shares_resources();
  if (shared_tasks) {
    const Index rows = n / std::max<Index>(1, sc.game.resources());
    root.section("game").require(
        rows == static_cast<Index>(array->size()), "alpha",
        fmt::format("has {} rows; give one per population ({})", rows, array->size()));
  }
  // Each population's strategies: the game's (shared), or a row's tasks (shared tasks).
  const Index default_size = shared_tasks ? sc.game.resources() : n;
  sc.populations.clear();
  bool any_size = false, any_count = false, all_counts = true;
  Count total = 0;
  for (std::size_t k = 0; k < array->size(); ++k) {
    TomlSection s((*array)[k].as_table(), fmt::format("population[{}]", k + 1), source);
    Population p;
    p.name = s.string("name", std::to_string(k + 1));
    any_size = any_size || s.has("strategies");
    p.strategies = s.integer("strategies", default_size);
    // 0 would mean "the game's" to the model; in a file it is a population without strategies.
    s.require(p.strategies >= 1 && p.strategies <= 1000, "strategies",
              fmt::format("a population needs 1 to 1000 strategies, got {}", p.strategies));
    p.mass = s.number("mass", 1.0 / static_cast<double>(array->size()));
    // kappa scales the shared rate; without one it would be silently ignored.
    if (s.has("kappa") && !shared_rate)
      s.fail("kappa",
             "sets the population's multiple of the [shared_rate]; without a [shared_rate] give "
             "the population its own rate instead");
    p.kappa = s.number("kappa", 1.0);
    if (s.has("N")) {
      s.require(!s.has("mass"), "N", "give mass or N, not both");
      const long long count = s.integer("N", 0);
      s.require(count >= 1 && count <= 1'000'000'000'000, "N",
                fmt::format("must be a whole number in 1..10^12, got {}", count));
      p.mass = static_cast<double>(count);  // normalised below
      total += count;
      any_count = true;
    } else {
      all_counts = false;
    }
    const Index size = p.strategies;
    p.protocol = read_protocol(own_or_file(s, root, "protocol", sc.origin));
    p.delays =
        read_delays(own_or_file(s, root, "delays", sc.origin), size, sc.origin, s.prefix() + ".");
    read_initial(own_or_file(s, root, "initial", sc.origin), size, p);
    // With [shared_rate] one policy sets every rate; an own rate would be silently ignored.
    if (shared_rate)
      s.require(!s.has("rate"), "rate",
                "[shared_rate] sets every population's rate; remove this one (kappa sets the "
                "population's multiple of the shared rate)");
    else
      p.rate = detail::read_rate_section(own_or_file(s, root, "rate", sc.origin));
    s.reject_unread("name, strategies, mass, N, kappa, protocol, delays, initial, rate");
    sc.populations.push_back(std::move(p));
  }
  if (any_count) {
    if (!all_counts) root.fail("population", "give N for every population or for none (then mass)");
    // The counts set the masses, and the number of agents unless agents.N gives another (a
    // validation's sizes, a sweep): the populations then keep their proportions.
    for (Population& p : sc.populations) p.mass /= static_cast<double>(total);
    if (!root.section("agents").has("N")) sc.agents.N = total;
  }
  const bool shared = coupling ? *coupling == "shared" : !any_size && !shared_tasks;
  sc.coupling = shared ? Coupling::kShared : Coupling::kBlocks;
}

Scenario read_scenario(const toml::table& table, const std::string& path,
                       const std::set<std::string>& overridden, const detail::KeyLines* lines) {
  Scenario sc;
  sc.source = path;
  sc.origin.file = path;
  sc.origin.overridden = overridden;
  const detail::TomlSource source{path, overridden, &sc.origin, lines};
  TomlSection root(&table, "", source);
  sc.name = root.string("name", std::filesystem::path(path).stem().string());
  std::optional<std::string> coupling;
  sc.game = read_game(root.section("game"), coupling);
  sc.time = read_time(root.section("time"));
  TomlSection meanfield = root.section("meanfield");
  sc.meanfield.step = meanfield.number("step", sc.meanfield.step);
  meanfield.reject_unread("step");
  sc.agents = read_agents(root.section("agents"));
  read_populations(root, table, source, coupling, sc);
  if (const toml::node* shared = table.get("shared_rate"); shared != nullptr) {
    sc.shared_rate = detail::read_rate_section(root.section("shared_rate"));
  }
  sc.ensemble = read_ensemble(root.section("ensemble"));
  sc.validate = read_validate(root.section("validate"));
  root.reject_unread(
      "name, [game], [protocol], [delays], [initial], [rate], [time], [meanfield], [agents], "
      "[ensemble], [validate], [[population]], [shared_rate]");
  return sc;
}

}  // namespace

ScenarioDocument::ScenarioDocument(std::shared_ptr<const Content> content)
    : content_(std::move(content)) {}

ScenarioDocument ScenarioDocument::from_text(const std::string& text, const std::string& source) {
  auto content = std::make_shared<Content>();
  content->source = source;
  content->log.file = source;
  try {
    content->table = toml::parse(text, source);
    content->lines = std::make_shared<const detail::KeyLines>(detail::key_lines(content->table));
    content->log.lines = content->lines.get();
  } catch (const toml::parse_error& e) {
    throw InputError(InputLocation{source, static_cast<long>(e.source().begin.line), ""},
                     fmt::format("not valid TOML: {}", e.description()));
  }
  return ScenarioDocument(std::move(content));
}

ScenarioDocument ScenarioDocument::from_file(const std::string& path) {
  return from_text(detail::read_input_file(path, "scenario"), path);
}

void ScenarioDocument::set(const Override& override) {
  set(std::vector<Override>{override});
}

void ScenarioDocument::set(const std::vector<Override>& overrides) {
  if (overrides.empty()) return;
  auto changed = std::make_shared<Content>(*content_);
  detail::apply_overrides(changed->table, overrides, changed->log);
  content_ = std::move(changed);
}

void ScenarioDocument::unset(const std::vector<std::string>& keys) {
  if (keys.empty()) return;
  auto changed = std::make_shared<Content>(*content_);
  detail::apply_unsets(changed->table, keys);
  content_ = std::move(changed);
}

const std::vector<std::string>& ScenarioDocument::notes() const {
  return content_->log.notes;
}

Scenario ScenarioDocument::read() const {
  return read_scenario(content_->table, content_->source, content_->log.overridden,
                       content_->lines.get());
}

Scenario ScenarioDocument::scenario(Uses uses, const ScenarioLimits& limits) const {
  Scenario sc = read();
  require_valid(sc, uses, limits);
  for (Population& p : sc.populations) {
    const double total = p.x0.sum() + p.y0.sum();  // 1 within 1e-9 (check_problem_structure)
    p.x0 /= total;
    p.y0 /= total;
  }
  return sc;
}

std::string ScenarioDocument::to_toml() const {
  return detail::write_toml(content_->table);
}

const std::string& ScenarioDocument::source() const {
  return content_->source;
}

}  // namespace popsim
