// trajectory.csv: header t,x1..xn,y1..yn,y,lambda,storage,dist_ne (analysis/quantities.hpp);
// numbers in shortest round-trip form, undefined values (storage for protocols other than
// Smith, dist_ne without a known equilibrium) as empty fields.
#pragma once

#include <string>

#include "popsim/analysis/quantities.hpp"
#include "popsim/core/trajectory.hpp"

namespace popsim {

std::string trajectory_csv(const Trajectory& path, const QuantityContext& context);

// Shortest round-trip decimal form; NaN as an empty field.
std::string format_number(double value);

}  // namespace popsim
