// Named parameters of a model component (a protocol, a rate policy), described once so that
// reading them, checking them and writing them cannot disagree. A component declares
//   template <class Fields> void describe(Fields& f)
// which calls, for each of its parameters in the order a user reads them, one of
//   f.positive(key, double&)                     allowed: > 0
//   f.at_least(key, double&, low)                allowed: >= low
//   f.between(key, double&, low, high, rule)     allowed: low < value < high; rule, e.g.
//                                                "0 < delta < 1/2", is how a message states it
//   f.any(key, double&)                          any finite number (cross-checks elsewhere)
//   f.optional_positive(key, std::optional<double>&)   absent, or > 0
//   f.optional_at_least(key, std::optional<double>&, low)   absent, or >= low
//   f.pairs(key, std::vector<std::pair<double, double>>&)   rows [a, b] (a rate table)
// The scenario reader reads each key into its value (absent keys keep the default), RangeCheck
// below reports every value outside its range, and the scenario writer writes them back.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "popsim/core/error.hpp"

namespace popsim {

// Appends a Violation for every described value outside its range; keys become
// "<prefix>.<key>".
class RangeCheck {
 public:
  RangeCheck(std::string prefix, Violations& out) : prefix_(std::move(prefix)), out_(out) {}

  void positive(const char* key, const double& value);
  void at_least(const char* key, const double& value, double low);
  void between(const char* key, const double& value, double low, double high, const char* rule);
  void any(const char* key, const double& value);
  void optional_positive(const char* key, const std::optional<double>& value);
  void optional_at_least(const char* key, const std::optional<double>& value, double low);
  void pairs(const char* /*key*/, const std::vector<std::pair<double, double>>& /*rows*/) {}

 private:
  bool finite(const char* key, double value);
  void fail(const char* key, std::string message);

  std::string prefix_;
  Violations& out_;
};

// The violations of one component's described parameters.
template <class Component>
void check_ranges(const Component& component, const std::string& prefix, Violations& out) {
  RangeCheck check(prefix, out);
  Component::describe(component, check);
}

}  // namespace popsim
