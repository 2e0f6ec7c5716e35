// python/interrupt.cpp — signal checks from the engine's event loop (see interrupt.hpp).
#include "python/interrupt.hpp"

namespace grangas::python {

Engine::Interrupt SignalCheck::predicate() {
  return [this] { return check(); };
}

bool SignalCheck::check() {
  // 10 ms between looks: a few per 0.2 s of latency allowed, and a GIL round trip (~1 us)
  // costs nothing at that rate even when kick events call the predicate every few dozen events.
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(10)) return false;
  last_ = now;
  pybind11::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) raised_ = true;  // the exception stays set in this thread
  return raised_;
}

bool advance_interruptible(Engine& e, double t) {
  SignalCheck signals;
  bool done = false;
  {
    pybind11::gil_scoped_release nogil;
    done = e.advance_to(t, signals.predicate());
  }
  if (!done && signals.raised()) throw pybind11::error_already_set();
  return done;
}

}  // namespace grangas::python
