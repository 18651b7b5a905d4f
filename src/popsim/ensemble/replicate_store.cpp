#include <algorithm>
#include <cmath>
#include <string>

#include "popsim/core/error.hpp"
#include "popsim/ensemble/replicate_store.hpp"

namespace popsim {
namespace {
// Equal, or both NaN: the change list then reproduces the column exactly.
bool same_value(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}
}  // namespace

ReplicateStore::ReplicateStore(int replicates)
    : replicates_(replicates),
      allocated_(std::make_unique<std::once_flag>()),
      stored_(static_cast<std::size_t>(replicates), 0) {}

std::size_t ReplicateStore::bytes_needed(int replicates, Index rows, Index strategies) {
  return static_cast<std::size_t>(replicates) * static_cast<std::size_t>(rows) *
         static_cast<std::size_t>(2 * strategies) * sizeof(double);
}

void ReplicateStore::allocate_for(const Trajectory& path) {
  rows_ = path.rows();
  n_ = path.strategies();
  populations_ = path.populations();
  lambda_changes_.assign(static_cast<std::size_t>(replicates_) * populations_, {});
  times_.resize(static_cast<std::size_t>(rows_));
  for (Index r = 0; r < rows_; ++r) times_[static_cast<std::size_t>(r)] = path.time(r);
  values_.assign(static_cast<std::size_t>(rows_) * replicates_ * 2 * n_, 0.0);
}

void ReplicateStore::check_grid(const Trajectory& path) const {
  if (path.rows() != rows_ || path.strategies() != n_ || path.populations() != populations_)
    throw RuntimeFailure("ensemble: replicates disagree on the output grid (" +
                         std::to_string(path.rows()) + " rows of " +
                         std::to_string(path.strategies()) + " strategies, expected " +
                         std::to_string(rows_) + " of " + std::to_string(n_) + ")");
  for (Index r = 0; r < rows_; ++r) {
    const double expected = times_[static_cast<std::size_t>(r)];
    // Grid times come from integer counters (t = k * step); allow only rounding differences.
    if (std::abs(path.time(r) - expected) > 1e-9 * (1.0 + std::abs(expected)))
      throw RuntimeFailure("ensemble: replicates disagree on output time " + std::to_string(r) +
                           " (" + std::to_string(path.time(r)) + " vs " + std::to_string(expected) +
                           ")");
  }
}

void ReplicateStore::put(int replicate, const Trajectory& path) {
  if (replicate < 0 || replicate >= replicates_)
    throw RuntimeFailure("ensemble: replicate index " + std::to_string(replicate) +
                         " out of range");
  std::call_once(*allocated_, [&] { allocate_for(path); });
  check_grid(path);
  auto& seen = stored_[static_cast<std::size_t>(replicate)];
  if (seen) throw RuntimeFailure("ensemble: replicate " + std::to_string(replicate) + " twice");
  for (Index row = 0; row < rows_; ++row) {
    double* out =
        values_.data() + (static_cast<std::size_t>(row) * replicates_ + replicate) * 2 * n_;
    const auto x = path.x(row);
    const auto y = path.y(row);
    std::copy(x.data(), x.data() + n_, out);
    std::copy(y.data(), y.data() + n_, out + n_);
    for (int q = 0; q < populations_; ++q) {
      auto& changes = changes_of(replicate, q);
      const double lambda = path.lambda(row, q);
      if (changes.empty() || !same_value(changes.back().second, lambda))
        changes.emplace_back(row, lambda);
    }
  }
  seen = 1;
}

bool ReplicateStore::complete() const {
  return std::all_of(stored_.begin(), stored_.end(), [](char s) { return s != 0; });
}

double ReplicateStore::lambda(int replicate, Index row, int population) const {
  const auto& changes = lambda_changes_[static_cast<std::size_t>(replicate) * populations_ +
                                        static_cast<std::size_t>(population)];
  const auto after = std::upper_bound(changes.begin(), changes.end(), row,
                                      [](Index r, const auto& change) { return r < change.first; });
  return std::prev(after)->second;
}

void ReplicateStore::append_row_to(int replicate, Index row, Trajectory& out, Vector& x_buf,
                                   Vector& y_buf) const {
  x_buf = Eigen::Map<const Vector>(x(replicate, row), n_);
  y_buf = Eigen::Map<const Vector>(y(replicate, row), n_);
  double lambdas[kMaxLambdaColumns];
  std::vector<double> many;
  double* rates = lambdas;
  if (populations_ > kMaxLambdaColumns) {
    many.resize(static_cast<std::size_t>(populations_));
    rates = many.data();
  }
  for (int q = 0; q < populations_; ++q) rates[q] = lambda(replicate, row, q);
  out.append(time(row), x_buf, y_buf, rates);
}

std::size_t ReplicateStore::bytes() const {
  std::size_t total = values_.capacity() * sizeof(double) + times_.capacity() * sizeof(Time);
  for (const auto& changes : lambda_changes_)
    total += changes.capacity() * sizeof(std::pair<Index, double>);
  return total + stored_.capacity();
}

}  // namespace popsim
