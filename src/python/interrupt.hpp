// python/interrupt.hpp — Ctrl-C inside the engine's event loop, for grangas.Engine.advance_to
// and grangas.Simulation.run.
//
// Engine::advance_to calls its interrupt predicate every EngineParams::interrupt_every events
// (2^14) and after every kick event: a cadence counted in events, so the events processed do not
// depend on when the predicate is asked, and an interrupted call leaves the state untouched and
// continues bit for bit. The predicate here reads the wall clock and, at most every 10 ms, takes
// the GIL and runs Python's signal handlers (PyErr_CheckSignals, the main thread only): a
// KeyboardInterrupt they raise stops the loop at once, and the call rethrows it with the GIL.
#pragma once
#include <pybind11/pybind11.h>

#include <chrono>

#include "engine/engine.hpp"

namespace grangas::python {

class SignalCheck {
 public:
  // The predicate to hand to the engine; valid while this object lives.
  Engine::Interrupt predicate();
  // Whether a Python signal handler raised (the exception is pending in the thread state).
  bool raised() const { return raised_; }

 private:
  bool check();
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  bool raised_ = false;
};

// e.advance_to(t) with the GIL released and signals checked as above. Returns true when t was
// reached; throws pybind11::error_already_set (KeyboardInterrupt) if a handler raised, with the
// engine interrupted: the next advance_to must ask for the same t (engine/engine.hpp).
bool advance_interruptible(Engine& e, double t);

}  // namespace grangas::python
