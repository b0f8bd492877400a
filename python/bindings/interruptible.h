// Long work from Python, interruptible with Ctrl-C: the work runs on a
// thread of its own with the GIL released, while the calling thread waits,
// every `tick` takes the GIL to run Python's signal handlers
// (PyErr_CheckSignals: SIGINT raises KeyboardInterrupt there) and the
// progress callback. A raised exception sets `stop`, which the engine polls
// as the CLI's SIGINT handler sets it; the work ends at its next check, its
// own cleanup done (a claimed run returned to pending, finished runs kept),
// and the exception is re-raised. The engine's result is never half used.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <future>
#include <optional>
#include <thread>
#include <utility>

namespace jumpsweep::python {

namespace py = pybind11;

// Calls work() (which must poll *stop) on a new thread; on_tick (may be
// empty; it may raise) runs with the GIL held about every `tick`. Returns
// work()'s value, or rethrows what it or the Python side raised.
template <class Result>
Result RunInterruptibly(const std::function<Result()>& work, std::atomic<bool>* stop,
                        const std::function<void()>& on_tick,
                        std::chrono::milliseconds tick = std::chrono::milliseconds(50)) {
  std::packaged_task<Result()> task(work);
  std::future<Result> done = task.get_future();
  std::optional<py::error_already_set> raised;
  {
    py::gil_scoped_release release;
    std::thread worker(std::move(task));
    while (done.wait_for(tick) != std::future_status::ready) {
      py::gil_scoped_acquire gil;
      if (raised) continue;  // already stopping: wait for the work to end
      try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (on_tick) on_tick();
      } catch (py::error_already_set& e) {
        raised.emplace(std::move(e));
        stop->store(true);
      }
    }
    worker.join();
  }
  if (raised) {
    try {
      done.get();  // the work's own outcome is dropped: the user stopped it
    } catch (...) {
    }
    throw std::move(*raised);
  }
  if (on_tick) on_tick();  // the final state
  return done.get();
}

}  // namespace jumpsweep::python
