#include "popsim/model/delays.hpp"

#include <cstdlib>

namespace popsim {

void Delays::forbid(Index from, Index to) {
  if (forbidden.empty()) forbidden.assign(static_cast<std::size_t>(d.size()), 0);
  forbidden[static_cast<std::size_t>(from * d.rows() + to)] = 1;
}

const TransitLaw& Delays::law_of(Index from, Index to) const {
  for (const PairLaw& p : pair_laws)
    if (p.from == from && p.to == to) return p.law;
  return law;
}

bool Delays::all_fixed() const {
  for (Index j = 0; j < d.rows(); ++j)
    for (Index i = 0; i < d.cols(); ++i)
      if (i != j && allowed(j, i) && d(j, i) > 0.0 && !law_of(j, i).is_fixed()) return false;
  return true;
}

double Delays::reach(Index from, Index to) const {
  const TransitLaw& own = law_of(from, to);
  if (own.is_fixed() || !(d(from, to) > 0.0)) return d(from, to);
  return own.quantile(d(from, to), own.bounded() ? 1.0 : kReachQuantile);
}

double Delays::max() const {
  double longest = 0.0;
  for (Index j = 0; j < d.rows(); ++j)
    for (Index i = 0; i < d.cols(); ++i)
      if (allowed(j, i)) longest = std::max(longest, reach(j, i));
  return longest;
}

Vector Delays::into_totals() const {
  Vector totals = Vector::Zero(d.cols());
  for (Index j = 0; j < d.rows(); ++j)
    for (Index i = 0; i < d.cols(); ++i)
      if (allowed(j, i)) totals[i] += reach(j, i);
  return totals;
}

Delays Delays::matrix(Matrix d) {
  Delays delays;
  delays.d = std::move(d);
  return delays;
}

Delays Delays::abs_diff(Index n, double scale) {
  Matrix d(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) d(j, i) = scale * static_cast<double>(std::abs(i - j));
  return matrix(std::move(d));
}

Delays Delays::uniform(Index n, double value) {
  Matrix d = Matrix::Constant(n, n, value);
  d.diagonal().setZero();
  return matrix(std::move(d));
}

Delays Delays::none(Index n) {
  return matrix(Matrix::Zero(n, n));
}

}  // namespace popsim
