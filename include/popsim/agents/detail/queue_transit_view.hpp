// The exact simulator's agents in transit as a policy sees them (model/rate/observation.hpp):
// each agent's departure time is its arrival time minus its pair's delay, binned into
// intervals of kBin time units (each interval's departures at a constant rate), masses 1 / N.
// Queues: either fixed-delay store, PairQueues or DelayQueues (their for_each_arrival and delay).
#pragma once

#include <algorithm>
#include <cmath>

#include "popsim/model/rate/observation.hpp"

namespace popsim {

template <class Queues>
class QueueTransitView final : public TransitView {
 public:
  static constexpr double kBin = 0.1;

  QueueTransitView(const Queues& queues, Index strategies, double population, Time now)
      : queues_(queues), n_(strategies), population_(population), now_(now) {}

  void history(double span, TransitHistory& out) const override {
    const auto bins = static_cast<Index>(std::max(1.0, std::ceil(span / kBin - 1e-9)));
    const double from = -static_cast<double>(bins) * kBin;
    out = TransitHistory{};
    for (Index b = 0; b <= bins; ++b) out.edges.push_back(from + static_cast<double>(b) * kBin);
    out.edges.back() = 0.0;
    out.mass.assign(static_cast<std::size_t>(bins), Matrix::Zero(n_, n_));
    const double share = 1.0 / population_;
    queues_.for_each_arrival([&](int q, double arrival) {
      const double departed = arrival - queues_.delay(q) - now_;  // <= 0
      const auto b =
          std::clamp<Index>(static_cast<Index>(std::floor((departed - from) / kBin)), 0, bins - 1);
      out.mass[static_cast<std::size_t>(b)](queues_.from(q), queues_.to(q)) += share;
    });
    for (std::size_t b = 0; b < out.mass.size(); ++b) {
      const Matrix rate = out.mass[b] / (out.edges[b + 1] - out.edges[b]);
      for (std::vector<Matrix>* m : {&out.start, &out.third, &out.two_thirds, &out.end})
        m->push_back(rate);
    }
  }

 private:
  const Queues& queues_;
  Index n_;
  double population_;
  Time now_;
};

}  // namespace popsim
