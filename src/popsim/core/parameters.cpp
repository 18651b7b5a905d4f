#include "popsim/core/parameters.hpp"

#include <fmt/format.h>

#include <cmath>

namespace popsim {

void RangeCheck::fail(const char* key, std::string message) {
  out_.push_back({prefix_.empty() ? key : prefix_ + "." + key, std::move(message)});
}

bool RangeCheck::finite(const char* key, double value) {
  if (std::isfinite(value)) return true;
  fail(key, "expected a finite number, got nan or inf");
  return false;
}

void RangeCheck::positive(const char* key, const double& value) {
  if (finite(key, value) && !(value > 0.0)) fail(key, fmt::format("must be > 0, got {}", value));
}

void RangeCheck::at_least(const char* key, const double& value, double low) {
  if (finite(key, value) && !(value >= low))
    fail(key, fmt::format("must be >= {}, got {}", low, value));
}

void RangeCheck::between(const char* key, const double& value, double low, double high,
                         const char* rule) {
  if (finite(key, value) && !(value > low && value < high))
    fail(key, fmt::format("must satisfy {}, got {}", rule, value));
}

void RangeCheck::any(const char* key, const double& value) {
  finite(key, value);
}

void RangeCheck::optional_positive(const char* key, const std::optional<double>& value) {
  if (value) positive(key, *value);
}

void RangeCheck::optional_at_least(const char* key, const std::optional<double>& value,
                                   double low) {
  if (value) at_least(key, *value, low);
}

}  // namespace popsim
