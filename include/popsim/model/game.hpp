// Payoff maps p = F(x) on the extended state space X_ext = {x >= 0, sum x <= 1}, with their
// Jacobians. The concrete maps are small structs with inline evaluation so that hot loops can
// std::visit once and then call them without indirection.
#pragma once

#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "popsim/core/types.hpp"

namespace popsim {

// F(x) = A x + c. The paper's rock-paper-scissors game is the matrix game
// A = [[0, -a, b], [b, 0, -a], [-a, b, 0]], c = 0.
struct LinearGame {
  Matrix A;
  Vector c;

  Index size() const { return A.rows(); }
  void payoff(const Vector& x, Vector& p) const { p.noalias() = A * x + c; }
  Matrix jacobian(const Vector& /*x*/) const { return A; }
};

// Task allocation / routing: F_i(x) = -(alpha_i + beta_i load_i^exponent), exponent >= 1 so
// that DF stays bounded on X_ext (the paper's Assumption 1). Strategy i uses resource r_i
// (a task, a road) and load_i = sum of x_k over the strategies k on the same resource: with one
// population r_i = i and load_i = x_i; several populations share tasks through r.
struct CongestionGame {
  Vector alpha;
  Vector beta;
  double exponent = 1.0;
  std::vector<Index> resource;  // r_i; empty: strategy i is resource i

  Index resource_of(Index i) const {
    return resource.empty() ? i : resource[static_cast<std::size_t>(i)];
  }
  // load_i for every strategy.
  void loads(const Vector& x, Vector& load) const;

  Index size() const { return alpha.size(); }
  void payoff(const Vector& x, Vector& p) const;
  Matrix jacobian(const Vector& x) const;
};

// A payoff map given as a function (the Python module's Game.from_callable), with its Jacobian
// or, without one, central differences. The engines cannot update its payoffs incrementally:
// the exact simulator evaluates F in full at every change of a count (agents/detail/
// payoff_kernels.hpp), and the analysis samples X_ext where it would be exact for the other
// games (B, contractivity, admissible rho; Nash equilibria by extragradient). The functions may
// be called from several threads at once; making them safe to call (and to copy) is theirs.
struct CallableGame {
  using Payoff = std::function<void(const Vector& x, Vector& p)>;  // p has size n on entry
  using Jacobian = std::function<Matrix(const Vector& x)>;

  Index n = 0;
  Payoff F;
  Jacobian DF;  // empty: central differences of F

  Index size() const { return n; }
  void payoff(const Vector& x, Vector& p) const {
    p.resize(n);
    F(x, p);
  }
  Matrix jacobian(const Vector& x) const;
};

class Game {
 public:
  using Model = std::variant<LinearGame, CongestionGame, CallableGame>;

  static Game rps(double a, double b);
  static Game matrix(Matrix A, Vector c);
  static Game congestion(Vector alpha, Vector beta, double exponent,
                         std::vector<Index> resource = {});
  // kind "callable"; `jacobian` may be empty.
  static Game callable(Index n, CallableGame::Payoff payoff, CallableGame::Jacobian jacobian = {});

  Index size() const;
  void payoff(const Vector& x, Vector& p) const;
  Vector payoff(const Vector& x) const;
  Matrix jacobian(const Vector& x) const;
  bool is_linear() const { return std::holds_alternative<LinearGame>(model_); }
  // A congestion game whose strategies share resources (several populations' tasks).
  bool shares_resources() const {
    const auto* g = std::get_if<CongestionGame>(&model_);
    return g != nullptr && !g->resource.empty();
  }
  // The number of distinct resources of a congestion game (its size otherwise).
  Index resources() const;

  const Model& model() const { return model_; }
  // "rps", "matrix", "congestion" or "callable"
  const std::string& kind() const { return kind_; }

 private:
  Game(std::string kind, Model model) : kind_(std::move(kind)), model_(std::move(model)) {}
  std::string kind_;
  Model model_;
};

}  // namespace popsim
