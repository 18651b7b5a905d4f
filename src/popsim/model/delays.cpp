#include "popsim/model/delays.hpp"

#include <cstdlib>

namespace popsim {

Delays Delays::abs_diff(Index n, double scale) {
  Matrix d(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) d(j, i) = scale * static_cast<double>(std::abs(i - j));
  return Delays{std::move(d), {}};
}

Delays Delays::uniform(Index n, double value) {
  Matrix d = Matrix::Constant(n, n, value);
  d.diagonal().setZero();
  return Delays{std::move(d), {}};
}

Delays Delays::none(Index n) {
  return Delays{Matrix::Zero(n, n), {}};
}

}  // namespace popsim
