// Running the engines from Python: with the GIL released, and interruptible by Ctrl-C.
#pragma once

#include <functional>

namespace popsim::python {

// Runs `work` on a new thread with the GIL released, while the calling thread (holding the GIL)
// wakes every 100 ms to run Python's signal handlers, where Ctrl-C raises KeyboardInterrupt,
// and then `tick` (progress reports; it may raise too). On such an exception it asks the
// engines to stop (the process-wide request of core/interrupt.hpp, which they poll every few
// thousand events), waits for them, clears the request and re-raises: a run ends within a
// fraction of a second, its partial results dropped. Otherwise `tick` runs once more at the end
// and an exception of `work` is rethrown here. The stop request is the process's: Ctrl-C stops
// the runs of every Python thread.
void run_interruptible(const std::function<void()>& work, const std::function<void()>& tick = {});

}  // namespace popsim::python
