// Revision protocols: given the in-game state x (not necessarily summing to 1: agents in transit
// are out of the game) and payoffs p, the probability rho_ij that an agent playing i switches
// to j != i at a revision opportunity; staying has the remaining probability.
//
// Each protocol is one file in model/protocols/ and everything about it is there:
//   kName, kScaleKey            its name in scenario files (protocol.kind) and its scale's key
//   describe(self, fields)      its parameters (core/parameters.hpp): read, checked, written
//   scale()                     rho (or logit's eta); RevisionScale (protocols/common.hpp)
//                               gives rho, its key and its scale() to the protocols that have it
//   switch_probabilities()      the definition, as an n x n matrix
//   pair_flux()                 optional: x_i rho_ij per pair for the mean field, when rho_ij
//                               depends on p_i and p_j only (no matrix in the solver's loop)
//   switching_functions(n)      where its rates have kinks (meanfield/detail/switching.hpp)
//   kAlwaysAdmissible, kWorstAtVertices, unit_row_sum()
//                               the admissibility bound (analysis/admissible.hpp): the largest
//                               row sum at scale 1, and whether it peaks at a vertex of X_ext
//   Kernel                      the agents' kernel (agents/detail/rate_kernels.hpp): total
//                               switch weights and the choice of destination in O(n)
// Adding a protocol: its file, its type in ProtocolModel below, tests and docs/scenario.md.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "popsim/core/types.hpp"
#include "popsim/model/protocols/bnn.hpp"
#include "popsim/model/protocols/common.hpp"
#include "popsim/model/protocols/logit.hpp"
#include "popsim/model/protocols/pairwise.hpp"
#include "popsim/model/protocols/smith.hpp"
#include "popsim/model/protocols/smith_power.hpp"

namespace popsim {

// The registry: every protocol popsim knows, in the order the documentation lists them.
using ProtocolModel = std::variant<Smith, Bnn, Pairwise, Logit, SmithPower>;

class Protocol {
 public:
  using Model = ProtocolModel;

  explicit Protocol(Model model) : model_(std::move(model)) {}

  void switch_probabilities(const Vector& x, const Vector& p, Matrix& out) const {
    std::visit([&](const auto& m) { m.switch_probabilities(x, p, out); }, model_);
  }
  Matrix switch_probabilities(const Vector& x, const Vector& p) const {
    Matrix out;
    switch_probabilities(x, p, out);
    return out;
  }

  bool is_smith() const { return std::holds_alternative<Smith>(model_); }
  // The name in scenario files: "smith", "bnn", ...
  std::string kind() const {
    return std::visit([](const auto& m) { return std::string(m.kName); }, model_);
  }
  // The key of the scale: "rho", or "eta" for logit.
  const char* scale_key() const {
    return std::visit([](const auto& m) { return m.kScaleKey; }, model_);
  }
  double scale() const {
    return std::visit([](const auto& m) { return m.scale(); }, model_);
  }
  // Admissible at every scale (logit: its probabilities are a distribution).
  bool always_admissible() const {
    return std::visit([](const auto& m) { return m.kAlwaysAdmissible; }, model_);
  }
  const Model& model() const { return model_; }
  Model& model() { return model_; }

 private:
  Model model_;
};

// "smith, bnn, pairwise, logit, smith-power": the registered names, for messages.
std::string protocol_names();

// The protocol called `kind`, with its default parameters; nullopt when there is none.
std::optional<Protocol> protocol_named(std::string_view kind);

}  // namespace popsim
