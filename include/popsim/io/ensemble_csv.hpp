// ensemble.csv: header t,quantity,mean,sd,q05,q50,q95; one line per (row, quantity), rows in
// time order and quantities in trajectory column order; numbers as in trajectory.csv. A sweep
// point's file has one more column per swept key first, named by the key and holding the
// point's value on every line, so that the file says which point it is and the points'
// files can be concatenated.
#pragma once

#include <string>
#include <vector>

#include "popsim/ensemble/statistics.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {

std::string ensemble_csv(const EnsembleStatistics& statistics,
                         const std::vector<Override>& point = {});

}  // namespace popsim
