#include "popsim/meanfield/detail/initial_arrivals.hpp"

#include <algorithm>

namespace popsim::meanfield_detail {

InitialArrivals::InitialArrivals(const TransitPairs& pairs, const Vector& y_to,
                                 const Vector& arrival_to)
    : transit_(static_cast<std::size_t>(pairs.delayed()), 0.0) {
  if (y_to.size() == 0 || !(y_to.array() > 0.0).any()) return;
  std::vector<int> into(static_cast<std::size_t>(pairs.strategies()), 0);
  for (Index k = 0; k < pairs.delayed(); ++k) ++into[static_cast<std::size_t>(pairs[k].to)];
  for (Index k = 0; k < pairs.delayed(); ++k) {
    const Index i = pairs[k].to;
    transit_[static_cast<std::size_t>(k)] = y_to[i] / into[static_cast<std::size_t>(i)];
  }
  const auto arrival = [&](Index i) { return arrival_to.size() > 0 ? arrival_to[i] : 0.0; };
  for (Index k = 0; k < pairs.delayed(); ++k) {
    const double mass = transit_[static_cast<std::size_t>(k)];
    if (mass > 0.0 && arrival(pairs[k].to) > 0.0)
      points_.push_back({k, arrival(pairs[k].to), mass});
  }
  std::stable_sort(points_.begin(), points_.end(),
                   [](const Point& a, const Point& b) { return a.time < b.time; });
  for (Index k = 0; k < pairs.in_history(); ++k) {
    const double mass = transit_[static_cast<std::size_t>(k)];
    if (!(mass > 0.0) || arrival(pairs[k].to) > 0.0) continue;
    Piece piece{k, mass, 0.0, 0.0, {}};
    if (k < pairs.grouped()) piece.nodes.push_back({pairs[k].delay, 1.0});
    for (const TransitReader& r : pairs.readers())
      if (r.pair == k) piece.nodes.push_back({r.lag, r.weight});
    for (const Node& node : piece.nodes) {
      piece.mean += node.weight * node.lag;
      piece.last = std::max(piece.last, node.lag);
    }
    pieces_.push_back(std::move(piece));
  }
  for (const TransitChain& c : pairs.chains()) {
    const double mass = transit_[static_cast<std::size_t>(c.pair)];
    if (mass > 0.0 && !(arrival(pairs[c.pair].to) > 0.0)) {
      stages_.emplace_back(c.first, mass / c.stages);
      chain_stage_count_.push_back(c.stages);
    }
  }
}

void InitialArrivals::transit(Vector& y) const {
  for (std::size_t k = 0; k < transit_.size(); ++k) y[static_cast<Index>(k)] = transit_[k];
}

void InitialArrivals::stages(Vector& z) const {
  for (std::size_t c = 0; c < stages_.size(); ++c)
    z.segment(stages_[c].first, chain_stage_count_[c]).setConstant(stages_[c].second);
}

void InitialArrivals::add_rates(Time t, bool left, double* r) const {
  for (const Piece& piece : pieces_) {
    if (t > piece.last) continue;
    double still = 0.0;  // the weight of the lags not yet reached
    for (const Node& node : piece.nodes)
      if (node.lag > t || (left && node.lag >= t && t > 0.0)) still += node.weight;
    r[piece.pair] += piece.mass * still / piece.mean;
  }
}

double InitialArrivals::cumulative(const Piece& piece, Time t) const {
  double sum = 0.0;
  for (const Node& node : piece.nodes) sum += node.weight * std::min(t, node.lag);
  return sum / piece.mean;  // exactly 1 once t passes every lag: the same sum
}

void InitialArrivals::add_delivered(Time t0, Time t1, double* out) const {
  for (const Piece& piece : pieces_) {
    if (t0 >= piece.last) continue;
    out[piece.pair] += piece.mass * (cumulative(piece, t1) - cumulative(piece, t0));
  }
}

}  // namespace popsim::meanfield_detail
