#include "toml_section.hpp"

#include <fmt/format.h>

#include <cmath>

namespace popsim::detail {
namespace {

// Every number of a scenario is at most this in magnitude: payoffs, their differences and
// squares (the storage function), products with rates and delays then stay finite.
constexpr double kMaxMagnitude = 1e100;

const char* type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date or time";
    default:
      return "something else";
  }
}

void collect_lines(const toml::node& node, const std::string& path, KeyLines& lines) {
  if (!path.empty()) lines[path] = static_cast<long>(node.source().begin.line);
  if (const toml::table* table = node.as_table()) {
    for (const auto& [key, child] : *table)
      collect_lines(child,
                    path.empty() ? std::string(key.str()) : path + "." + std::string(key.str()),
                    lines);
  } else if (const toml::array* array = node.as_array()) {
    for (std::size_t k = 0; k < array->size(); ++k)
      if ((*array)[k].is_table())
        collect_lines((*array)[k], path + "[" + std::to_string(k + 1) + "]", lines);
  }
}

}  // namespace

KeyLines key_lines(const toml::table& table) {
  KeyLines lines;
  collect_lines(table, "", lines);
  return lines;
}

long TomlSource::line_of(const std::string& dotted, const toml::node* node) const {
  if (node != nullptr && node->source().begin.line > 0)
    return static_cast<long>(node->source().begin.line);
  if (lines == nullptr) return 0;
  const auto found = lines->find(dotted);
  return found != lines->end() ? found->second : 0;
}

TomlSection::TomlSection(const toml::table* table, std::string prefix, const TomlSource& source)
    : table_(table), prefix_(std::move(prefix)), source_(source) {
  if (table_ != nullptr && source_.origin != nullptr && !prefix_.empty())
    source_.origin->lines[prefix_] = source_.line_of(prefix_, table_);
}

std::string TomlSection::dotted(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

bool TomlSection::holds_rows(const std::string& key) const {
  const toml::node* node = table_ != nullptr ? table_->get(key) : nullptr;
  const toml::array* array = node != nullptr ? node->as_array() : nullptr;
  return array != nullptr && !array->empty() && (*array)[0].is_array();
}

bool TomlSection::has(const std::string& key) const {
  return table_ != nullptr && table_->contains(key);
}

InputLocation TomlSection::where(const std::string& key) const {
  const std::string dotted = this->dotted(key);
  if (source_.overridden.count(dotted) > 0) return {"command line", 0, "--set " + dotted};
  long line = 0;
  if (table_ != nullptr) {
    if (const toml::node* node = table_->get(key))
      line = source_.line_of(dotted, node);
    else
      line = source_.line_of(prefix_, table_);
  }
  return {source_.file, line, dotted};
}

InputLocation TomlSection::where() const {
  const long line = table_ != nullptr ? source_.line_of(prefix_, table_) : 0;
  return {source_.file, line, prefix_};
}

void TomlSection::fail(const std::string& key, const std::string& what) const {
  throw InputError(where(key), what);
}

const toml::node* TomlSection::lookup(const std::string& key) {
  read_.insert(key);
  const toml::node* node = table_ != nullptr ? table_->get(key) : nullptr;
  if (node != nullptr && source_.origin != nullptr)
    source_.origin->lines[dotted(key)] = source_.line_of(dotted(key), node);
  return node;
}

double TomlSection::as_number(const toml::node& node, const std::string& key) const {
  double value = 0.0;
  if (const auto* f = node.as_floating_point())
    value = f->get();
  else if (const auto* i = node.as_integer())
    value = static_cast<double>(i->get());
  else
    fail(key, fmt::format("expected a number, got {}", type_name(node)));
  if (!std::isfinite(value)) fail(key, "expected a finite number, got nan or inf");
  if (std::abs(value) > kMaxMagnitude)
    fail(key, fmt::format("expected a number of magnitude at most 1e100 (larger ones overflow the "
                          "model's computations), got {}",
                          value));
  return value;
}

double TomlSection::number(const std::string& key, double fallback) {
  return optional_number(key).value_or(fallback);
}

std::optional<double> TomlSection::optional_number(const std::string& key) {
  const toml::node* node = lookup(key);
  if (node == nullptr) return std::nullopt;
  return as_number(*node, key);
}

std::optional<long long> whole_number(const toml::node& node) {
  if (const auto* i = node.as_integer()) return i->get();
  if (const auto* f = node.as_floating_point()) {
    const double v = f->get();
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9.0e15)
      return static_cast<long long>(v);
  }
  return std::nullopt;
}

long long TomlSection::integer(const std::string& key, long long fallback) {
  const toml::node* node = lookup(key);
  if (node == nullptr) return fallback;
  if (const auto value = whole_number(*node)) return *value;
  fail(key, "expected a whole number");
}

double TomlSection::positive(const std::string& key, double fallback) {
  const double v = number(key, fallback);
  require(v > 0.0, key, fmt::format("must be > 0, got {}", v));
  return v;
}

double TomlSection::non_negative(const std::string& key, double fallback) {
  const double v = number(key, fallback);
  require(v >= 0.0, key, fmt::format("must be >= 0, got {}", v));
  return v;
}

std::optional<double> TomlSection::optional_positive(const std::string& key) {
  const auto v = optional_number(key);
  require(!v || *v > 0.0, key, fmt::format("must be > 0, got {}", v ? *v : 0.0));
  return v;
}

std::optional<std::string> TomlSection::optional_string(const std::string& key) {
  const toml::node* node = lookup(key);
  if (node == nullptr) return std::nullopt;
  if (const auto* s = node->as_string()) return s->get();
  fail(key, "expected a string in double quotes");
}

std::string TomlSection::string(const std::string& key, const std::string& fallback) {
  return optional_string(key).value_or(fallback);
}

std::optional<Vector> TomlSection::vector(const std::string& key) {
  const toml::node* node = lookup(key);
  if (node == nullptr) return std::nullopt;
  const toml::array* array = node->as_array();
  if (array == nullptr) fail(key, "expected an array of numbers, e.g. [0.5, 0.5]");
  Vector v(static_cast<Index>(array->size()));
  for (std::size_t k = 0; k < array->size(); ++k)
    v[static_cast<Index>(k)] = as_number((*array)[k], key);
  return v;
}

std::optional<Matrix> TomlSection::matrix(const std::string& key) {
  const toml::node* node = lookup(key);
  if (node == nullptr) return std::nullopt;
  const toml::array* rows = node->as_array();
  if (rows == nullptr || rows->empty())
    fail(key, "expected an array of rows, e.g. [[0, 1], [1, 0]]");
  const toml::array* first = (*rows)[0].as_array();
  if (first == nullptr) fail(key, "expected an array of rows, e.g. [[0, 1], [1, 0]]");
  Matrix m(static_cast<Index>(rows->size()), static_cast<Index>(first->size()));
  for (std::size_t r = 0; r < rows->size(); ++r) {
    const toml::array* row = (*rows)[r].as_array();
    if (row == nullptr || row->size() != first->size())
      fail(key, fmt::format("row {} has {} entries, row 1 has {}: every row needs the same length",
                            r + 1, row == nullptr ? 0 : row->size(), first->size()));
    for (std::size_t c = 0; c < row->size(); ++c)
      m(static_cast<Index>(r), static_cast<Index>(c)) = as_number((*row)[c], key);
  }
  return m;
}

std::optional<std::vector<long long>> TomlSection::integers(const std::string& key) {
  const toml::node* node = lookup(key);
  if (node == nullptr) return std::nullopt;
  const toml::array* array = node->as_array();
  if (array == nullptr) fail(key, "expected an array of whole numbers, e.g. [1000, 10000]");
  std::vector<long long> values;
  for (const toml::node& item : *array) {
    const double v = as_number(item, key);
    if (v != std::floor(v) || std::abs(v) > 9.0e15) fail(key, "expected whole numbers");
    values.push_back(static_cast<long long>(v));
  }
  return values;
}

TomlSection TomlSection::section(const std::string& key) {
  const toml::node* node = lookup(key);
  if (node != nullptr && !node->is_table()) fail(key, "expected a table [" + dotted(key) + "]");
  return TomlSection(node != nullptr ? node->as_table() : nullptr, dotted(key), source_);
}

std::vector<TomlSection> TomlSection::tables(const std::string& key) {
  const toml::node* node = lookup(key);
  std::vector<TomlSection> out;
  if (node == nullptr) return out;
  const toml::array* array = node->as_array();
  if (array == nullptr || !array->is_array_of_tables())
    fail(key, "expected an array of tables ([[" + dotted(key) + "]], or [{ ... }, { ... }])");
  for (std::size_t k = 0; k < array->size(); ++k) {
    const std::string name = dotted(key) + "[" + std::to_string(k + 1) + "]";
    if (source_.origin != nullptr)
      source_.origin->lines[name] = source_.line_of(name, &(*array)[k]);
    out.emplace_back((*array)[k].as_table(), name, source_);
  }
  return out;
}

void TomlSection::reject_unread(const std::string& allowed_hint) const {
  if (table_ == nullptr) return;
  for (const auto& [key, node] : *table_) {
    const std::string name(key.str());
    if (read_.count(name) == 0) fail(name, "unknown key (allowed here: " + allowed_hint + ")");
  }
}

}  // namespace popsim::detail
