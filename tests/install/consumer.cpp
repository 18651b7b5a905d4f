// A program built against an installed popsim (find_package(popsim CONFIG)): a problem built in
// code, checked, and solved. Prints the final in-game shares.
#include <cstdio>

#include "popsim/analysis/problem_check.hpp"
#include "popsim/meanfield/solver.hpp"

int main() {
  popsim::Problem problem;  // the paper's game, Smith rho = 1/4, d_ji = |i - j|
  problem.populations[0].x0 = popsim::Vector{{0.6, 0.3, 0.1}};
  popsim::Violations problems;
  popsim::check_problem(problem, problems);
  if (!problems.empty()) return 1;
  const popsim::MeanfieldResult result = popsim::solve_meanfield(problem, popsim::MeanfieldSpec{});
  const auto x = result.path.x(result.path.rows() - 1);
  std::printf("%.6f %.6f %.6f\n", x[0], x[1], x[2]);
  return 0;
}
