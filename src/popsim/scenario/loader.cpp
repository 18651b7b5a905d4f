// The scenario file (TOML) -> Scenario, with every key checked. Schema: README.md, "Scenario
// files". Each section is read by one function below; the order of checks is: syntax, then
// each key's type and range, then consistency between sections (dimensions, admissible rho).
#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "overrides.hpp"
#include "popsim/agents/tau_leap.hpp"
#include "popsim/analysis/analysis.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/file_bytes.hpp"
#include "popsim/scenario/scenario.hpp"
#include "rate_reader.hpp"
#include "toml_section.hpp"

namespace popsim {
namespace {

using detail::TomlSection;

constexpr Count kMaxAgents = 1'000'000'000'000;  // 10^12
// Bounds on the work and memory a scenario can ask for, so that a typo (a step of 1e-300, a
// delay of 1e9) is an error now rather than a run that never ends or exhausts memory.
constexpr Index kMaxStrategies = 1000;     // the analysis alone is O(n^3)
constexpr double kMaxSteps = 1e9;          // mean-field steps
constexpr double kMaxControlPoints = 1e8;  // as many as the agent simulators take
// The mean-field solver's rounding tolerances are absolute (64 ulps of times of order 1, about
// 1e-14): a step of 1e-300 made its grid search count to 1e286.
constexpr double kMinStep = 1e-9;
// The mean-field solver keeps the departures of every step within the longest delay.
constexpr double kMaxHistorySteps = 1e7;

void require(bool ok, TomlSection& section, const std::string& key, const std::string& what) {
  if (!ok) section.fail(key, what);
}

double positive(TomlSection& s, const std::string& key, double fallback) {
  const double v = s.number(key, fallback);
  require(v > 0.0, s, key, fmt::format("must be > 0, got {}", v));
  return v;
}

Game read_game(TomlSection s) {
  if (!s.present())
    throw InputError(
        s.where(), "the [game] section is required (kind = \"rps\" | \"matrix\" | \"congestion\")");
  const auto kind = s.optional_string("kind");
  if (!kind) s.fail("kind", "is required: \"rps\", \"matrix\" or \"congestion\"");
  if (*kind == "rps") {
    const double a = positive(s, "a", 1.0);
    const double b = positive(s, "b", 2.0);
    s.reject_unread("kind, a, b");
    return Game::rps(a, b);
  }
  if (*kind == "matrix") {
    const auto A = s.matrix("A");
    if (!A) s.fail("A", "is required for kind = \"matrix\": an n x n array of rows");
    require(A->rows() == A->cols(), s, "A",
            fmt::format("must be square, got {} rows of {} entries", A->rows(), A->cols()));
    const Vector c = s.vector("c").value_or(Vector::Zero(A->rows()));
    require(c.size() == A->rows(), s, "c",
            fmt::format("needs {} entries (one per strategy), got {}", A->rows(), c.size()));
    s.reject_unread("kind, A, c");
    return Game::matrix(*A, c);
  }
  if (*kind == "congestion") {
    const auto alpha = s.vector("alpha");
    const auto beta = s.vector("beta");
    if (!alpha) s.fail("alpha", "is required for kind = \"congestion\": one number per strategy");
    if (!beta) s.fail("beta", "is required for kind = \"congestion\": one number per strategy");
    require(beta->size() == alpha->size(), s, "beta",
            fmt::format("needs {} entries like alpha, got {}", alpha->size(), beta->size()));
    require((beta->array() >= 0.0).all(), s, "beta",
            "entries must be >= 0 (congestion lowers payoffs)");
    const double exponent = s.number("exponent", 1.0);
    require(exponent >= 1.0, s, "exponent",
            fmt::format("must be >= 1 so that DF stays bounded, got {}", exponent));
    s.reject_unread("kind, alpha, beta, exponent");
    return Game::congestion(*alpha, *beta, exponent);
  }
  s.fail("kind", fmt::format("unknown game '{}' (allowed: rps, matrix, congestion)", *kind));
}

Protocol read_protocol(TomlSection s) {
  const std::string kind = s.string("kind", "smith");
  if (kind == "logit") {
    const double eta = positive(s, "eta", 0.1);
    s.reject_unread("kind, eta");
    return Protocol(Logit{eta});
  }
  const double rho = positive(s, "rho", 0.25);
  s.reject_unread("kind, rho");
  if (kind == "smith") return Protocol(Smith{rho});
  if (kind == "bnn") return Protocol(Bnn{rho});
  if (kind == "pairwise") return Protocol(Pairwise{rho});
  s.fail("kind", fmt::format("unknown protocol '{}' (allowed: smith, bnn, pairwise, logit)", kind));
}

Delays read_delays(TomlSection s, Index n) {
  const std::string kind = s.string("kind", "abs_diff");
  Delays delays;
  if (kind == "abs_diff") {
    const double scale = s.number("scale", 1.0);
    require(scale >= 0.0, s, "scale", fmt::format("must be >= 0, got {}", scale));
    s.reject_unread("kind, scale");
    return Delays::abs_diff(n, scale);
  }
  if (kind == "uniform") {
    const double value = s.number("value", 1.0);
    require(value >= 0.0, s, "value", fmt::format("must be >= 0, got {}", value));
    s.reject_unread("kind, value");
    return Delays::uniform(n, value);
  }
  if (kind == "none") {
    s.reject_unread("kind");
    return Delays::none(n);
  }
  if (kind == "matrix") {
    const auto d = s.matrix("d");
    if (!d) s.fail("d", "is required for kind = \"matrix\": d[j][i] = transit time j -> i");
    require(d->rows() == n && d->cols() == n, s, "d",
            fmt::format("must be {} x {} (one row and column per strategy), got {} x {}", n, n,
                        d->rows(), d->cols()));
    require((d->array() >= 0.0).all(), s, "d", "entries must be >= 0");
    require(d->diagonal().isZero(0.0), s, "d", "the diagonal must be 0 (staying takes no time)");
    s.reject_unread("kind, d");
    return Delays{*d};
  }
  s.fail("kind",
         fmt::format("unknown delays '{}' (allowed: abs_diff, uniform, none, matrix)", kind));
}

Vector read_initial(TomlSection s, Index n) {
  Vector x = s.vector("x").value_or(Vector::Constant(n, 1.0 / static_cast<double>(n)));
  s.reject_unread("x");
  require(x.size() == n, s, "x",
          fmt::format("needs {} entries (one per strategy), got {}", n, x.size()));
  require((x.array() >= 0.0).all(), s, "x", "entries must be >= 0");
  require(std::abs(x.sum() - 1.0) <= 1e-9, s, "x",
          fmt::format("must lie on the simplex (sum to 1 within 1e-9), sums to {}", x.sum()));
  return x / x.sum();  // exactly on the simplex, so that mass is conserved from the start
}

TimeSpec read_time(TomlSection s, const ScenarioLimits& limits) {
  TimeSpec time;
  time.horizon = positive(s, "horizon", time.horizon);
  time.output_step = positive(s, "output_step", time.output_step);
  s.reject_unread("horizon, output_step");
  require(time.output_step <= time.horizon, s, "output_step", "must not exceed time.horizon");
  const double rows = time.horizon / time.output_step;
  const bool forced = limits.max_output_rows > ScenarioLimits::kDefaultOutputRows;
  require(rows <= limits.max_output_rows, s, "output_step",
          fmt::format("gives {:.0f} output rows; at most {:.0f} are allowed{}", rows,
                      limits.max_output_rows,
                      forced ? "" : " (--force allows up to 10^8; every row is kept in memory)"));
  return time;
}

AgentsSpec read_agents(TomlSection s) {
  AgentsSpec a;
  const long long N = s.integer("N", a.N);
  require(N >= 1 && N <= kMaxAgents, s, "N",
          fmt::format("must be a whole number in 1..10^12, got {}", N));
  a.N = N;
  const long long seed = s.integer("seed", static_cast<long long>(a.seed));
  require(seed >= 0, s, "seed", "must be >= 0");
  a.seed = static_cast<std::uint64_t>(seed);
  a.method = s.string("method", a.method);
  require(a.method == "exact" || a.method == "tau-leap", s, "method",
          fmt::format("unknown method '{}' (allowed: exact, tau-leap)", a.method));
  a.tau = positive(s, "tau", a.tau);
  a.control_step = positive(s, "control_step", a.control_step);
  s.reject_unread("N, seed, method, tau, control_step");
  return a;
}

EnsembleSpec read_ensemble(TomlSection s) {
  EnsembleSpec e;
  e.present = s.present();
  const long long r = s.integer("replicates", e.replicates);
  require(r >= 1 && r <= 10'000'000, s, "replicates", fmt::format("must be in 1..10^7, got {}", r));
  e.replicates = static_cast<int>(r);
  s.reject_unread("replicates");
  return e;
}

ValidateSpec read_validate(TomlSection s) {
  ValidateSpec v;
  v.present = s.present();
  if (auto sizes = s.integers("N")) {
    require(sizes->size() >= 2, s, "N", "needs at least two population sizes to fit a slope");
    v.N.clear();
    for (long long N : *sizes) {
      require(N >= 1 && N <= kMaxAgents, s, "N",
              fmt::format("sizes must be in 1..10^12, got {}", N));
      require(v.N.empty() || N > v.N.back(), s, "N", "sizes must increase");
      v.N.push_back(N);
    }
  }
  const long long r = s.integer("replicates", v.replicates);
  require(r >= 2 && r <= 10'000'000, s, "replicates",
          fmt::format("must be in 2..10^7 (a confidence interval needs 2), got {}", r));
  v.replicates = static_cast<int>(r);
  s.reject_unread("N, replicates");
  return v;
}

bool is_plain_folder_name(const std::string& name) {
  const auto control = [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; };
  return !name.empty() && name != "." && name != ".." &&
         name.find_first_of("/\\") == std::string::npos &&
         std::none_of(name.begin(), name.end(), control);
}

// The step of the mean-field solver: meanfield.step, or the shortest positive delay when that
// is shorter (a step never spans an arrival of its own departures).
double meanfield_step(const Scenario& sc) {
  double step = sc.meanfield.step;
  for (double d : sc.delays.d.reshaped())
    if (d > 0.0) step = std::min(step, d);
  return step;
}

// The key that set the delays: "scale", "value" or "d" by kind.
std::string delay_key(TomlSection delays) {
  const std::string kind = delays.string("kind", "abs_diff");
  if (kind == "uniform") return "value";
  if (kind == "matrix") return "d";
  return kind == "abs_diff" ? "scale" : "kind";
}

// The mean-field solver's steps to the horizon and its history (kMaxSteps, kMaxHistorySteps).
void check_meanfield_work(const Scenario& sc, TomlSection& root) {
  const double step = meanfield_step(sc);
  const double steps = sc.time.horizon / step;
  TomlSection delays = root.section("delays");
  TomlSection meanfield = root.section("meanfield");
  if (step < sc.meanfield.step) {
    const std::string what =
        fmt::format("the shortest positive delay {} bounds the mean-field step", step);
    require(step >= kMinStep, delays, delay_key(delays),
            what + "; it must be at least 1e-9 (a delay of 0 means no transit)");
    require(steps <= kMaxSteps, delays, delay_key(delays),
            fmt::format("{} and gives {:.3g} steps to time.horizon; at most 10^9 are allowed (a "
                        "delay of 0 means no transit)",
                        what, steps));
  }
  require(step >= kMinStep, meanfield, "step",
          fmt::format("must be at least 1e-9, got {} (the solver's rounding tolerances are "
                      "absolute: measure time in longer units)",
                      step));
  require(steps <= kMaxSteps, meanfield, "step",
          fmt::format("gives {:.3g} steps to time.horizon; at most 10^9 are allowed", steps));
  const double spanned = sc.delays.max() / step;
  require(spanned <= kMaxHistorySteps, delays, delay_key(delays),
          fmt::format("the longest delay {} spans {:.3g} mean-field steps of {}: the solver would "
                      "keep that many steps of history, at most 10^7 are allowed (shorten the "
                      "delays or lengthen meanfield.step)",
                      sc.delays.max(), spanned, step));
}

// The agent simulators' control points and tau-leap steps to the horizon.
void check_agents_work(const Scenario& sc, TomlSection& root) {
  TomlSection agents = root.section("agents");
  const double points = sc.time.horizon / sc.agents.control_step;
  require(points < kMaxControlPoints, agents, "control_step",
          fmt::format("gives {:.3g} control points to time.horizon; fewer than 10^8 are allowed",
                      points));
  if (sc.agents.method != "tau-leap") return;
  // The simulator's own checks (tau divides the output and control steps, the number of leaps
  // and bucket slots), reported here against the file's line of agents.tau.
  try {
    check_tau_leap_inputs(sc);
  } catch (const InputError& e) {
    agents.fail("tau",
                e.where().key == "agents.tau" ? e.reason() : e.where().key + ": " + e.reason());
  }
}

// Cross-section checks that need the whole scenario.
void check_consistency(Scenario& sc, TomlSection& root) {
  TomlSection protocol = root.section("protocol");
  const double scale = sc.protocol.scale();
  const double scale_max = largest_admissible_scale(sc.game, sc.protocol);  // inf for logit
  if (scale > scale_max * (1.0 + 1e-12))
    protocol.fail("rho",
                  fmt::format("{} is not admissible: some switch probabilities would sum to more "
                              "than 1 somewhere on the extended state space; the largest "
                              "admissible value is {}",
                              scale, scale_max));
  TomlSection meanfield = root.section("meanfield");
  require(sc.meanfield.step <= sc.time.output_step, meanfield, "step",
          "must not exceed time.output_step");
  TomlSection rate = root.section("rate");
  detail::check_rate_consistency(sc, rate);
}

Scenario read_scenario(const toml::table& table, const detail::TomlSource& source,
                       const std::string& path, const ScenarioLimits& limits) {
  TomlSection root(&table, "", source);
  Scenario sc;
  sc.source = path;
  sc.name = root.string("name", std::filesystem::path(path).stem().string());
  require(is_plain_folder_name(sc.name), root, "name",
          "must be a plain folder name (no slashes or control characters)");
  sc.game = read_game(root.section("game"));
  const Index n = sc.game.size();
  if (n < 2 || n > kMaxStrategies)
    root.section("game").fail(
        sc.game.kind() == "matrix" ? "A" : "alpha",
        fmt::format("a game needs at least 2 strategies and at most {}, got {}", kMaxStrategies,
                    n));
  sc.protocol = read_protocol(root.section("protocol"));
  sc.delays = read_delays(root.section("delays"), n);
  sc.x0 = read_initial(root.section("initial"), n);
  sc.rate = detail::read_rate_section(root.section("rate"));
  sc.time = read_time(root.section("time"), limits);
  TomlSection meanfield = root.section("meanfield");
  sc.meanfield.step = positive(meanfield, "step", sc.meanfield.step);
  meanfield.reject_unread("step");
  sc.agents = read_agents(root.section("agents"));
  sc.ensemble = read_ensemble(root.section("ensemble"));
  sc.validate = read_validate(root.section("validate"));
  root.reject_unread(
      "name, [game], [protocol], [delays], [initial], [rate], [time], [meanfield], [agents], "
      "[ensemble], [validate]");
  check_meanfield_work(sc, root);
  check_agents_work(sc, root);
  check_consistency(sc, root);  // last: the admissible scale is the costliest check
  return sc;
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::vector<Override>& overrides, const ScenarioLimits& limits) {
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(InputLocation{source, static_cast<long>(e.source().begin.line), ""},
                     fmt::format("not valid TOML: {}", e.description()));
  }
  detail::TomlSource origin{source, {}};
  detail::apply_overrides(table, overrides, origin.overridden);
  return read_scenario(table, origin, source, limits);
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides,
                       const ScenarioLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(InputLocation{path, 0, ""}, "no such scenario file");
  const std::optional<std::string> text = read_file_bytes(path);
  if (!text) throw InputError(InputLocation{path, 0, ""}, "cannot read the scenario file");
  return parse_scenario(*text, path, overrides, limits);
}

}  // namespace popsim
