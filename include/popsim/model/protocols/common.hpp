// What every revision protocol file shares (model/protocol.hpp says what a protocol provides).
#pragma once

#include "popsim/core/types.hpp"

namespace popsim {

inline double positive_part(double v) {
  return v > 0.0 ? v : 0.0;
}

// A switching function of a protocol: g = p[up] - p[down], or p[up] - pbar when down < 0 (pbar
// the in-game average payoff of population `block`). Where g changes sign a switch rate has a
// kink: continuous, with a jump in its slope. The mean-field solver lands its steps on those
// times.
struct SwitchingFunction {
  Index up;
  Index down;
  int block = 0;
};

// The revision scale rho of the protocols whose switch probabilities are rho times a scale-free
// function of the state (all but logit): a protocol derives from it for its parameter, its key
// and its scale().
struct RevisionScale {
  static constexpr const char* kScaleKey = "rho";
  double rho = 0.25;

  template <class Self, class Fields>
  static void describe(Self& self, Fields& f) {
    f.positive("rho", self.rho);
  }
  double scale() const { return rho; }
};

}  // namespace popsim
