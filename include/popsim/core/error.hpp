// One exception type for everything a user can get wrong (bad input, bad usage). The command
// line turns it into a message and exit status 2; the library never prints or exits.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace popsim {

// Where in the input a problem sits. Empty fields are left out of the message.
struct InputLocation {
  std::string file;  // scenario path, or "command line"
  long line = 0;     // 1-based; 0 when unknown
  std::string key;   // dotted key, e.g. "game.a", or an option name
};

class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, const std::string& what);
  explicit InputError(const std::string& what) : InputError(InputLocation{}, what) {}

  const InputLocation& where() const { return where_; }
  const std::string& reason() const { return reason_; }

 private:
  InputLocation where_;
  std::string reason_;
};

// One thing wrong with an input, found by a check that knows nothing of files: the key path of
// the value in the scenario's terms ("protocol.rho", "delays.d[2][0]") and what is allowed. The
// scenario loader turns the key path into a file and line (scenario/check.hpp).
struct Violation {
  std::string key;
  std::string message;
};
using Violations = std::vector<Violation>;

// Throws InputError for the first violation, named by its key path; returns when there is none.
void throw_first(const Violations& violations);

// A failure found while running (a payoff map that produced NaN, say): not the user's typo,
// but still reported with context rather than as a crash.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace popsim
