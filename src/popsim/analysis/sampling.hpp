// Internal to the game analysis: the deterministic sample of the extended state space
// X_ext = {x >= 0, sum x <= 1} used wherever an answer cannot be computed exactly.
#pragma once

#include <cstddef>
#include <vector>

#include "popsim/core/types.hpp"

namespace popsim::detail {

// The lattice {k / m : k in N^n, sum k <= m} for the largest m in [1, 64] with at most
// max_points points, which contains 0, every vertex e_i and (for m >= n) interior points;
// plus the barycenter 1/n and half of it. When even m = 1 is too many points, 0, the two
// barycentric points and the first vertices up to max_points. Order: lexicographic in k.
std::vector<Vector> extended_state_sample(Index n, std::size_t max_points);

// The vertices 0, e_1, ..., e_n of X_ext.
std::vector<Vector> extended_vertices(Index n);

// States of several populations at once: one state of each population's list (factors[q],
// scaled by its mass) side by side in the flat state. All combinations when there are at most
// max_points of them, else max_points of them evenly spread over the mixed-radix order.
std::vector<Vector> product_states(const std::vector<std::vector<Vector>>& factors,
                                   const std::vector<double>& masses, std::size_t max_points);

}  // namespace popsim::detail
