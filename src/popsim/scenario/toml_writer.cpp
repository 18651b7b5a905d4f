#include "toml_writer.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

#include "popsim/core/error.hpp"

namespace popsim::detail {
namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
          out += fmt::format("\\u{:04X}", static_cast<unsigned char>(c));
        else
          out += c;
    }
  }
  return out + "\"";
}

bool is_bare(const std::string& key) {
  if (key.empty()) return false;
  for (const char c : key)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  return true;
}

std::string key_text(const std::string& key) {
  return is_bare(key) ? key : quoted(key);
}

// TOML floats need a fraction or an exponent: 1 is an integer, 1.0 a float.
std::string float_text(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::string text = fmt::format("{}", value);  // shortest round trip
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string value_text(const toml::node& node);

std::string inline_table(const toml::table& table) {
  std::string out = "{";
  const char* separator = " ";
  for (const auto& [key, node] : table) {
    out += separator + key_text(std::string(key.str())) + " = " + value_text(node);
    separator = ", ";
  }
  return out + (table.empty() ? "}" : " }");
}

std::string value_text(const toml::node& node) {
  if (const auto* s = node.as_string()) return quoted(s->get());
  if (const auto* i = node.as_integer()) return fmt::format("{}", i->get());
  if (const auto* f = node.as_floating_point()) return float_text(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* table = node.as_table()) return inline_table(*table);
  if (const auto* array = node.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < array->size(); ++k)
      out += (k ? ", " : "") + value_text(*array->get(k));
    return out + "]";
  }
  // Dates and times: no scenario key takes one, and the reader rejects them.
  throw InputError("a date or time value cannot be written back as a scenario value");
}

void write_table(const toml::table& table, const std::string& path, std::string& out) {
  for (const auto& [key, node] : table)
    if (!node.is_table()) out += key_text(std::string(key.str())) + " = " + value_text(node) + "\n";
  for (const auto& [key, node] : table) {
    if (!node.is_table()) continue;
    const std::string name = (path.empty() ? "" : path + ".") + key_text(std::string(key.str()));
    out += (out.empty() ? "[" : "\n[") + name + "]\n";
    write_table(*node.as_table(), name, out);
  }
}

}  // namespace

std::string write_toml(const toml::table& table) {
  std::string out;
  write_table(table, "", out);
  return out;
}

}  // namespace popsim::detail
