// Where a protocol's departure fluxes have kinks (each protocol lists its switching functions:
// model/protocols/common.hpp). Smith and pairwise switch rates contain [p_j - p_i]_+, BNN's
// [p_j - pbar]_+: where the bracket changes sign the flux is continuous but its slope jumps, and
// a Runge-Kutta step across such a point is only second-order accurate. The solver lands its
// steps on these sign changes (and on their delayed echoes t* + d_ji).
#pragma once

#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/meanfield/detail/transit_pairs.hpp"
#include "popsim/model/protocol.hpp"
#include "popsim/model/protocols/common.hpp"

namespace popsim {

// The protocol's switching functions (empty for logit, whose rates are smooth).
std::vector<SwitchingFunction> switching_functions(const Protocol& protocol, Index strategies);

inline double in_game_average(const Vector& x, const Vector& p) {
  const double s = x.sum();
  return s > 0.0 ? x.dot(p) / s : 0.0;
}

inline double switching_value(const SwitchingFunction& f, const Vector& p, double pbar) {
  return p[f.up] - (f.down >= 0 ? p[f.down] : pbar);
}

// The switches whose rates have the kink of f.
std::vector<Index> affected_pairs(const SwitchingFunction& f, const TransitPairs& pairs);

}  // namespace popsim
