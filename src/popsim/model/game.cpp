#include "popsim/model/game.hpp"

#include <algorithm>
#include <cmath>

namespace popsim {

void CongestionGame::loads(const Vector& x, Vector& load) const {
  if (resource.empty()) {
    load = x;
    return;
  }
  Vector per_resource = Vector::Zero(size());
  for (Index i = 0; i < size(); ++i) per_resource[resource_of(i)] += x[i];
  load.resize(size());
  for (Index i = 0; i < size(); ++i) load[i] = per_resource[resource_of(i)];
}

void CongestionGame::payoff(const Vector& x, Vector& p) const {
  p.resize(size());
  if (resource.empty()) {
    for (Index i = 0; i < size(); ++i)
      p[i] = -(alpha[i] + beta[i] * std::pow(std::max(x[i], 0.0), exponent));
    return;
  }
  Vector load;
  loads(x, load);
  for (Index i = 0; i < size(); ++i)
    p[i] = -(alpha[i] + beta[i] * std::pow(std::max(load[i], 0.0), exponent));
}

Matrix CongestionGame::jacobian(const Vector& x) const {
  Matrix J = Matrix::Zero(size(), size());
  Vector load;
  loads(x, load);
  for (Index i = 0; i < size(); ++i) {
    // d/dx x^e = e x^(e-1); written so that exponent == 1 gives beta exactly, also at x = 0.
    const double slope =
        exponent == 1.0 ? 1.0 : exponent * std::pow(std::max(load[i], 0.0), exponent - 1.0);
    for (Index k = 0; k < size(); ++k)
      if (resource_of(k) == resource_of(i)) J(i, k) = -beta[i] * slope;
  }
  return J;
}

Matrix CallableGame::jacobian(const Vector& x) const {
  if (DF) return DF(x);
  // Central differences with a step relative to x_k, one-sided where x_k - h would leave
  // X_ext (x >= 0), since F may not be defined there (powers of x).
  Matrix J(n, n);
  Vector shifted = x, above(n), below(n);
  for (Index k = 0; k < n; ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[k]));
    const double low = std::max(x[k] - h, 0.0);
    const double high = x[k] + h;
    shifted[k] = high;
    payoff(shifted, above);
    shifted[k] = low;
    payoff(shifted, below);
    shifted[k] = x[k];
    J.col(k) = (above - below) / (high - low);
  }
  return J;
}

Game Game::rps(double a, double b) {
  Matrix A(3, 3);
  A << 0.0, -a, b,  //
      b, 0.0, -a,   //
      -a, b, 0.0;
  return Game("rps", LinearGame{std::move(A), Vector::Zero(3)});
}

Game Game::matrix(Matrix A, Vector c) {
  if (c.size() == 0) c = Vector::Zero(A.rows());
  return Game("matrix", LinearGame{std::move(A), std::move(c)});
}

Game Game::congestion(Vector alpha, Vector beta, double exponent, std::vector<Index> resource) {
  return Game("congestion",
              CongestionGame{std::move(alpha), std::move(beta), exponent, std::move(resource)});
}

Index Game::resources() const {
  const auto* g = std::get_if<CongestionGame>(&model_);
  if (g == nullptr || g->resource.empty()) return size();
  return *std::max_element(g->resource.begin(), g->resource.end()) + 1;
}

Game Game::callable(Index n, CallableGame::Payoff payoff, CallableGame::Jacobian jacobian) {
  return Game("callable", CallableGame{n, std::move(payoff), std::move(jacobian)});
}

Index Game::size() const {
  return std::visit([](const auto& g) { return g.size(); }, model_);
}

void Game::payoff(const Vector& x, Vector& p) const {
  std::visit([&](const auto& g) { g.payoff(x, p); }, model_);
}

Vector Game::payoff(const Vector& x) const {
  Vector p(size());
  payoff(x, p);
  return p;
}

Matrix Game::jacobian(const Vector& x) const {
  return std::visit([&](const auto& g) { return g.jacobian(x); }, model_);
}

}  // namespace popsim
