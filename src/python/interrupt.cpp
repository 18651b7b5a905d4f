#include "interrupt.hpp"

#include <Python.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "bindings.hpp"
#include "popsim/core/interrupt.hpp"

namespace popsim::python {
namespace {

constexpr std::chrono::milliseconds kTick{100};

}  // namespace

void run_interruptible(const std::function<void()>& work, const std::function<void()>& tick) {
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    done = true;
    finished.notify_one();
  });
  for (bool ended = false; !ended;) {
    {
      py::gil_scoped_release release;
      std::unique_lock lock(mutex);
      ended = finished.wait_for(lock, kTick, [&] { return done; });
    }
    if (ended) break;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (tick) tick();
    } catch (...) {
      request_stop();
      {
        py::gil_scoped_release release;
        worker.join();
      }
      clear_stop_request();
      throw;
    }
  }
  {
    // Without the GIL: the worker may still take it as it ends (its Python thread state goes,
    // game.cpp).
    py::gil_scoped_release release;
    worker.join();
  }
  if (failure) std::rethrow_exception(failure);
  if (tick) tick();
}

}  // namespace popsim::python
