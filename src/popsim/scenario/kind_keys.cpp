#include "kind_keys.hpp"

#include <map>
#include <variant>

#include "popsim/core/registry.hpp"
#include "popsim/model/protocol.hpp"
#include "popsim/model/rate/rate_spec.hpp"
#include "toml_fields.hpp"

namespace popsim::detail {
namespace {

// The described parameters of a component (a protocol, a rate spec), as keys.
template <class Variant>
std::vector<std::string> described_keys(const Variant& component) {
  KeyNames names;
  std::visit([&](const auto& model) { std::decay_t<decltype(model)>::describe(model, names); },
             component);
  std::vector<std::string> keys;
  const std::string& text = names.text();
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t comma = text.find(", ", start);
    keys.push_back(text.substr(start, comma - start));
    start = comma == std::string::npos ? text.size() : comma + 2;
  }
  return keys;
}

// The kinds read by read_game and read_delays (document.cpp), with their keys.
const std::map<std::string, std::vector<std::string>>& game_kinds() {
  static const std::map<std::string, std::vector<std::string>> kinds = {
      {"rps", {"a", "b"}}, {"matrix", {"A", "c"}}, {"congestion", {"alpha", "beta", "exponent"}}};
  return kinds;
}
const std::map<std::string, std::vector<std::string>>& delay_kinds() {
  static const std::map<std::string, std::vector<std::string>> kinds = {
      {"abs_diff", {"scale"}}, {"uniform", {"value"}}, {"none", {}}, {"matrix", {"d"}}};
  return kinds;
}

// The transit laws (transit_reader.cpp) with their shape keys.
const std::map<std::string, std::vector<std::string>>& law_kinds() {
  static const std::map<std::string, std::vector<std::string>> kinds = {
      {"fixed", {}},           {"exponential", {}},   {"erlang", {"shape"}},  {"gamma", {"shape"}},
      {"uniform", {"spread"}}, {"lognormal", {"cv"}}, {"empirical", {"file"}}};
  return kinds;
}

bool has_law(const std::string& section) {
  return section == "delays" || section == "delays.pair";
}

std::optional<std::vector<std::string>> listed(
    const std::map<std::string, std::vector<std::string>>& kinds, const std::string& kind) {
  const auto found = kinds.find(kind);
  if (found == kinds.end()) return std::nullopt;
  return found->second;
}

}  // namespace

bool chooses_kind(const std::string& section, const std::string& key) {
  if (key == "law") return has_law(section);
  if (section == "game" || section == "protocol" || section == "delays") return key == "kind";
  return section == "rate" && key == "policy";
}

std::string default_kind(const std::string& section, const std::string& key) {
  if (key == "law") return "fixed";
  if (section == "protocol") return "smith";
  if (section == "delays") return "abs_diff";
  if (section == "rate") return "fixed";
  return "";
}

std::optional<std::vector<std::string>> keys_of_kind(const std::string& section,
                                                     const std::string& key,
                                                     const std::string& kind) {
  if (key == "law") return has_law(section) ? listed(law_kinds(), kind) : std::nullopt;
  if (section == "game") return listed(game_kinds(), kind);
  if (section == "delays") return listed(delay_kinds(), kind);
  if (section == "protocol") {
    const std::optional<Protocol> protocol = protocol_named(kind);
    if (!protocol) return std::nullopt;
    return described_keys(protocol->model());
  }
  if (section == "rate") {
    const std::optional<RateSpec> rate = alternative_named<RateSpec>(kind);
    if (!rate) return std::nullopt;
    return described_keys(*rate);
  }
  return std::nullopt;
}

}  // namespace popsim::detail
