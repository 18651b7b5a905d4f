// The revision protocols as the exact simulator needs them: each protocol's Kernel (defined in
// its own file, model/protocols/*.hpp). compute() fills raw weights w_i with
// r_i = scale() * w_i, r_i = sum_{j != i} rho_ij(x, p) the total switch probability of an agent
// playing i; given i and u uniform on [0, w_i), destination() returns j with probability
// rho_ij / r_i. Keeping the common factor (rho, rho / s, 1 / sum exp) out of the per-strategy
// loops saves a pass per event. Both take the number of strategies n as an argument so that a
// simulator compiled for a fixed n gets fully unrolled loops. kUsesShares says whether x is
// read (if not, the simulator need not keep it current between resyncs). The kernels compute
// the protocols' switch_probabilities (the tests check that they agree), in O(n) or O(n log n)
// per call and without allocation.
#pragma once

#include "popsim/core/types.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

template <class ProtocolModel>
typename ProtocolModel::Kernel make_rate_kernel(const ProtocolModel& protocol, Index n) {
  return typename ProtocolModel::Kernel(protocol, n);
}

}  // namespace popsim
