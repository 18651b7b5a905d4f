#include "transit_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "input_file.hpp"

namespace popsim::detail {
namespace {

// The fields of one CSV line, trimmed.
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
  }
  return fields;
}

double number_at(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw std::invalid_argument(fmt::format("{}: '{}' is not a number", where, text));
  return v;
}

// A CSV of transit times: a header `time` and one sample per line, or a header
// `lower,upper,weight` and one bin per line (consecutive bins share their edges). Lines starting
// with # are comments. `name`: the file as the scenario gives it, for the messages.
EmpiricalShape read_empirical(const std::string& path, const std::string& name) {
  const std::string text = read_input_file(path, "transit-time");
  std::stringstream in(text);
  std::string line, header;
  long number = 0;
  std::vector<double> samples, edges, weights;
  while (std::getline(in, line)) {
    ++number;
    const auto fields = fields_of(line);
    if (fields.empty() || (fields.size() == 1 && fields[0].empty()) || fields[0].rfind('#', 0) == 0)
      continue;
    const std::string where = fmt::format("{}:{}", name, number);
    if (header.empty()) {
      if (fields == std::vector<std::string>{"time"})
        header = "time";
      else if (fields == std::vector<std::string>{"lower", "upper", "weight"})
        header = "histogram";
      else
        throw std::invalid_argument(where +
                                    ": the header must be `time` (samples) or "
                                    "`lower,upper,weight` (a histogram)");
      continue;
    }
    if (header == "time") {
      if (fields.size() != 1) throw std::invalid_argument(where + ": one sample per line");
      const double v = number_at(fields[0], where);
      if (!(v >= 0.0) || !std::isfinite(v))
        throw std::invalid_argument(
            fmt::format("{}: sample {} is not a transit time (finite, >= 0)", where, v));
      samples.push_back(v);
    } else {
      if (fields.size() != 3)
        throw std::invalid_argument(where + ": three fields per line: lower, upper, weight");
      const double lower = number_at(fields[0], where), upper = number_at(fields[1], where);
      const double weight = number_at(fields[2], where);
      if (edges.empty()) edges.push_back(lower);
      if (lower != edges.back())
        throw std::invalid_argument(fmt::format(
            "{}: the bin starts at {}, the previous one ends at {}: bins must be consecutive",
            where, lower, edges.back()));
      if (!(lower >= 0.0) || !(weight >= 0.0))
        throw std::invalid_argument(
            fmt::format("{}: edges and weights must be >= 0, got {}, {}", where, lower, weight));
      edges.push_back(upper);
      weights.push_back(weight);
    }
  }
  if (header.empty()) throw std::invalid_argument(name + ": no rows (not even a header)");
  return header == "time"
             ? EmpiricalShape::from_samples(std::move(samples), name)
             : EmpiricalShape::from_histogram(std::move(edges), std::move(weights), name);
}

// One law: `law` and its shape parameters (only those of the family are allowed).
TransitLaw read_law(TomlSection& s, const TransitLaw& fallback) {
  TransitLaw law = fallback;
  if (s.has("law")) {
    const std::string name = s.string("law", "fixed");
    const std::optional<TransitFamily> family = family_named(name);
    if (!family)
      s.fail("law", fmt::format("unknown law '{}' (allowed: {})", name, kTransitFamilyNames));
    law = TransitLaw{};
    law.family = *family;
  }
  const auto only_for = [&](const char* key, bool allowed, const char* families) {
    if (s.has(key) && !allowed)
      s.fail(key, fmt::format("is a parameter of {}, not of law = \"{}\"", families,
                              family_name(law.family)));
  };
  const TransitFamily f = law.family;
  only_for("shape", f == TransitFamily::kErlang || f == TransitFamily::kGamma, "erlang and gamma");
  only_for("cv", f == TransitFamily::kLognormal, "lognormal");
  only_for("spread", f == TransitFamily::kUniform, "uniform");
  only_for("file", f == TransitFamily::kEmpirical, "empirical");
  law.shape = s.number("shape", f == TransitFamily::kErlang || f == TransitFamily::kGamma
                                    ? fallback.family == f ? fallback.shape : 2.0
                                    : law.shape);
  law.cv = s.number("cv", law.cv);
  law.spread = s.number("spread", law.spread);
  if (f == TransitFamily::kEmpirical && !law.empirical) {
    const std::optional<std::string> file = s.optional_string("file");
    if (!file) s.fail("law", "law = \"empirical\" needs file = \"times.csv\" (samples or bins)");
    std::filesystem::path path(*file);
    if (path.is_relative() && !s.file().empty())
      path = std::filesystem::path(s.file()).parent_path() / path;
    try {
      law.empirical = std::make_shared<const EmpiricalShape>(read_empirical(path.string(), *file));
    } catch (const std::invalid_argument& e) {
      s.fail("file", e.what());
    } catch (const InputError& e) {
      s.fail("file", fmt::format("{}: {}", *file, e.reason()));
    }
  }
  return law;
}

// A strategy index of a pair or a forbidden move: a whole number in 0..n-1.
Index strategy_at(TomlSection& s, const std::string& key, double value, Index n) {
  s.require(value == std::floor(value) && value >= 0.0 && value < static_cast<double>(n), key,
            fmt::format("strategies are numbered 0..{}, got {}", n - 1, value));
  return static_cast<Index>(value);
}

}  // namespace

void read_transit(TomlSection& s, Index n, Delays& delays) {
  delays.law = read_law(s, TransitLaw::fixed());
  for (TomlSection& pair : s.tables("pair")) {
    PairLaw p;
    if (!pair.has("from") || !pair.has("to"))
      pair.fail("from", "a pair needs from and to (strategies 0..n-1)");
    p.from = strategy_at(pair, "from", pair.number("from", 0), n);
    p.to = strategy_at(pair, "to", pair.number("to", 0), n);
    p.law = read_law(pair, delays.law);
    pair.reject_unread("from, to, law, shape, cv, spread, file");
    delays.pair_laws.push_back(std::move(p));
  }
  // A matrix of the wrong size is check_problem_structure's to report; no mask to set then.
  if (delays.d.rows() != n || delays.d.cols() != n) {
    s.claim("forbidden");
    return;
  }
  if (const std::optional<Matrix> moves = s.matrix("forbidden")) {
    s.require(moves->cols() == 2, "forbidden",
              "expected pairs [from, to] of strategies, e.g. [[0, 2], [2, 0]]");
    for (Index r = 0; r < moves->rows(); ++r) {
      const Index from = strategy_at(s, "forbidden", (*moves)(r, 0), n);
      const Index to = strategy_at(s, "forbidden", (*moves)(r, 1), n);
      s.require(from != to, "forbidden", fmt::format("[{}, {}] is no move", from, to));
      delays.forbid(from, to);
    }
  }
}

}  // namespace popsim::detail
