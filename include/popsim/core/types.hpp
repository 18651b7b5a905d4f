// The one place where popsim's numeric aliases are defined.
#pragma once

#include <Eigen/Dense>
#include <cstdint>

namespace popsim {

using Index = Eigen::Index;
using Time = double;
using Count = std::int64_t;  // agent counts: N up to 10^12 needs 64 bits

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using CountVector = Eigen::Matrix<Count, Eigen::Dynamic, 1>;

}  // namespace popsim
