// Long C++ work that Ctrl-C can stop: the work runs on a worker thread without the GIL while
// the calling thread waits in short slices and, between them, takes the GIL to run Python's
// signal handlers (which run only on the main thread, and only when Python code gets the
// chance). On a pending exception (KeyboardInterrupt) it raises the cancel flag the work
// polls, waits for the work to stop, and raises that exception.
#pragma once
#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <future>
#include <utility>

namespace nusselt::python {

// Called with the GIL held. work(cancel) must return soon after cancel reads true; what it
// returns (or throws) then is discarded.
template <class Work>
auto run_interruptible(Work work) -> decltype(work(std::declval<const std::atomic<bool>&>())) {
  namespace py = pybind11;
  std::atomic<bool> cancel{false};
  auto result = std::async(std::launch::async, [&] { return work(cancel); });
  for (;;) {
    bool done;
    {
      py::gil_scoped_release nogil;
      done = result.wait_for(std::chrono::milliseconds(20)) == std::future_status::ready;
    }
    if (done) return result.get(); // rethrows the work's exception, if any
    if (PyErr_CheckSignals() != 0) break;
  }
  cancel = true;
  {
    py::gil_scoped_release nogil;
    result.wait();
  }
  try {
    result.get();
  } catch (...) { // the stopped work's own outcome: superseded by the interrupt
  }
  throw py::error_already_set(); // the signal handler's exception (KeyboardInterrupt)
}

} // namespace nusselt::python
