// Registries of named alternatives: a std::variant whose alternative types each carry a static
// kName (protocols, rate policies) is the registry itself. These two helpers turn names into
// alternatives and back, so that adding a type to the variant is all it takes to register it.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace popsim {

// The alternatives' names in variant order, joined by ", " (for "allowed: ..." messages).
template <class Variant>
std::string alternative_names() {
  std::string names;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((names += (I == 0 ? "" : ", ") + std::string(std::variant_alternative_t<I, Variant>::kName)),
     ...);
  }
  (std::make_index_sequence<std::variant_size_v<Variant>>{});
  return names;
}

// The default-constructed alternative called `name`; nullopt when none is.
template <class Variant>
std::optional<Variant> alternative_named(std::string_view name) {
  std::optional<Variant> found;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((std::variant_alternative_t<I, Variant>::kName == name
          ? void(found.emplace(std::in_place_index<I>))
          : void()),
     ...);
  }
  (std::make_index_sequence<std::variant_size_v<Variant>>{});
  return found;
}

// The name of the alternative `value` holds.
template <class Variant>
std::string_view alternative_name(const Variant& value) {
  return std::visit([](const auto& v) -> std::string_view { return v.kName; }, value);
}

}  // namespace popsim
