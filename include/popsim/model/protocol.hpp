// Revision protocols: given the in-game state x (not necessarily summing to 1, agents in
// transit are out of the game) and payoffs p, the probability rho_ij that an agent playing i
// switches to j != i at a revision opportunity. Staying has the remaining probability.
// Definitions follow Sandholm, with shares taken among the agents in the game:
//   smith     rho [p_j - p_i]_+
//   bnn       rho [p_j - pbar]_+,  pbar = sum_k x_k p_k / s,  s = sum_k x_k
//   pairwise  rho (x_j / s) [p_j - p_i]_+
//   logit     exp(p_j / eta) / sum_k exp(p_k / eta)   (choosing i again means staying)
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <variant>

#include "popsim/core/types.hpp"

namespace popsim {

inline double positive_part(double v) {
  return v > 0.0 ? v : 0.0;
}

struct Smith {
  double rho = 0.25;
  void switch_probabilities(const Vector& /*x*/, const Vector& p, Matrix& out) const {
    const Index n = p.size();
    out.resize(n, n);
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j < n; ++j) out(i, j) = i == j ? 0.0 : rho * positive_part(p[j] - p[i]);
  }
};

struct Bnn {
  double rho = 0.25;
  void switch_probabilities(const Vector& x, const Vector& p, Matrix& out) const {
    const Index n = p.size();
    const double s = x.sum();
    const double pbar = s > 0.0 ? x.dot(p) / s : 0.0;
    out.resize(n, n);
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j < n; ++j) out(i, j) = i == j ? 0.0 : rho * positive_part(p[j] - pbar);
  }
};

struct Pairwise {
  double rho = 0.25;
  void switch_probabilities(const Vector& x, const Vector& p, Matrix& out) const {
    const Index n = p.size();
    const double s = x.sum();
    out.resize(n, n);
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j < n; ++j)
        out(i, j) = (i == j || s <= 0.0) ? 0.0 : rho * (x[j] / s) * positive_part(p[j] - p[i]);
  }
};

struct Logit {
  double eta = 0.1;
  void switch_probabilities(const Vector& /*x*/, const Vector& p, Matrix& out) const {
    const Index n = p.size();
    const double top = p.maxCoeff();  // subtract the maximum: exp never overflows
    out.resize(n, n);
    double total = 0.0;
    for (Index j = 0; j < n; ++j) total += out(0, j) = std::exp((p[j] - top) / eta);
    // Every row has the same choice probabilities; row 0 holds the weights until the end.
    for (Index i = n - 1; i >= 0; --i)
      for (Index j = 0; j < n; ++j) out(i, j) = i == j ? 0.0 : out(0, j) / total;
  }
};

class Protocol {
 public:
  using Model = std::variant<Smith, Bnn, Pairwise, Logit>;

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
  std::string kind() const;
  // rho for smith, bnn and pairwise; eta for logit.
  double scale() const;
  const Model& model() const { return model_; }

 private:
  Model model_;
};

inline std::string Protocol::kind() const {
  struct Name {
    const char* operator()(const Smith&) const { return "smith"; }
    const char* operator()(const Bnn&) const { return "bnn"; }
    const char* operator()(const Pairwise&) const { return "pairwise"; }
    const char* operator()(const Logit&) const { return "logit"; }
  };
  return std::visit(Name{}, model_);
}

inline double Protocol::scale() const {
  return std::visit(
      [](const auto& m) {
        if constexpr (std::is_same_v<std::decay_t<decltype(m)>, Logit>)
          return m.eta;
        else
          return m.rho;
      },
      model_);
}

}  // namespace popsim
