// The threads that popsim's parallel loops run on: oneTBB's, in an arena of `threads` threads.
// A ThreadSanitizer build (POPSIM_SANITIZE=thread, tools/test-tsan) runs them on plain
// std::threads instead: Debian's libtbb is not instrumented, so TSan cannot see how TBB hands
// work between threads and reports every hand-off as a data race, burying any race of popsim's
// own (the replicate store and the checkpoint written from several threads). The work and its
// results are the same either way.
#pragma once

#include <cstddef>
#include <functional>

namespace popsim {

// `threads` calls of `worker` at once; returns when all have returned, then rethrows the first
// exception thrown. Workers already running go on to their end (stopping them is the caller's
// part); oneTBB may skip one that had not started.
void run_workers(int threads, const std::function<void()>& worker);

// body(begin, end) over consecutive chunks covering [0, count), on `threads` threads.
void parallel_ranges(std::size_t count, int threads,
                     const std::function<void(std::size_t begin, std::size_t end)>& body);

}  // namespace popsim
