#include "popsim/tuning/meanfield_batch.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <chrono>

namespace popsim {

std::vector<MeanfieldOutcome> solve_meanfields(const std::vector<MeanfieldRun>& runs, int threads) {
  std::vector<MeanfieldOutcome> outcomes(runs.size());
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, runs.size(), [&](std::size_t k) {
      const auto start = std::chrono::steady_clock::now();
      try {
        outcomes[k].result = solve_meanfield(*runs[k].problem, runs[k].spec);
      } catch (...) {
        outcomes[k].failure = std::current_exception();
      }
      outcomes[k].wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
  });
  return outcomes;
}

}  // namespace popsim
