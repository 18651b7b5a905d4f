#include <oneapi/tbb/info.h>

#include <algorithm>
#include <string>

#include "popsim/core/error.hpp"
#include "popsim/ensemble/ensemble.hpp"

namespace popsim {

int default_threads() {
  return tbb::info::default_concurrency();
}

void check_replicates(int replicates, const char* option) {
  if (replicates < 1)
    throw InputError(
        InputLocation{"command line", 0, option},
        "the number of replicates must be at least 1, got " + std::to_string(replicates));
}

void check_threads(int threads, const char* option) {
  if (threads < 1 || threads > 1024)
    throw InputError(
        InputLocation{"command line", 0, option},
        "the number of threads must be between 1 and 1024, got " + std::to_string(threads));
}

ThreadCount threads_for(int requested, const char* option) {
  check_threads(requested, option);
  return {requested, std::min(requested, default_threads())};
}

}  // namespace popsim
