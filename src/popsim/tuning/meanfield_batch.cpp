#include "popsim/tuning/meanfield_batch.hpp"

#include <chrono>

#include "popsim/ensemble/thread_pool.hpp"

namespace popsim {

std::vector<MeanfieldOutcome> solve_meanfields(const std::vector<MeanfieldRun>& runs, int threads) {
  std::vector<MeanfieldOutcome> outcomes(runs.size());
  parallel_ranges(runs.size(), threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const auto start = std::chrono::steady_clock::now();
      try {
        outcomes[k].result = solve_meanfield(*runs[k].problem, runs[k].spec);
      } catch (...) {
        outcomes[k].failure = std::current_exception();
      }
      outcomes[k].wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  });
  return outcomes;
}

}  // namespace popsim
