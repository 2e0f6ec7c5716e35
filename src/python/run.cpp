// python/run.cpp — grangas.run / grangas.resume: the run driver of `grangas run` (run/run.hpp),
// so the outputs are those of the CLI for the same config and seed; and grangas.analyze, the
// analyze_run of `grangas analyze` (run/analyze.hpp).
//
// The run goes on a worker thread with the GIL released; the calling (main) thread wakes every
// 0.1 s to forward progress to the Python callback and to look for Ctrl-C with
// PyErr_CheckSignals(). An interrupt sets run/stop.hpp's flag (request_stop), which the run loop
// polls at its boundaries: it writes a checkpoint and returns 130, and the Python layer then
// raises KeyboardInterrupt. Python's own SIGINT handler stays installed (no
// install_stop_handlers()), so a notebook's "interrupt kernel" takes the same path.
#include "run/run.hpp"

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "io/config.hpp"
#include "python/bindings.hpp"
#include "run/analyze.hpp"
#include "run/out_dir.hpp"
#include "run/stop.hpp"

namespace grangas::python {

namespace {

struct Report {
  double done = 0, total = 1;
  std::string status;
};

struct Shared {
  std::mutex mu;
  std::condition_variable cv;
  bool finished = false;
  std::deque<Report> reports;  // every boundary's progress, in order, until delivered
  int rc = 0;
  std::exception_ptr error;
};

}  // namespace

py::tuple drive(const std::function<int(RunOptions&)>& body, RunOptions options,
                const py::object& callback) {
  Shared sh;
  options.progress = [&sh](double done, double total, const std::string& status) {
    std::lock_guard<std::mutex> lock(sh.mu);
    sh.reports.push_back({done, total, status});
  };
  clear_stop();
  bool interrupted = false;
  std::optional<py::error_already_set> callback_error;
  std::thread worker;
  {
    py::gil_scoped_release nogil;
    worker = std::thread([&] {
      int rc = 0;
      std::exception_ptr err;
      try {
        rc = body(options);
      } catch (...) {
        err = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(sh.mu);
      sh.rc = rc;
      sh.error = err;
      sh.finished = true;
      sh.cv.notify_all();
    });
  }
  for (;;) {
    bool finished = false;
    std::deque<Report> reports;
    {
      py::gil_scoped_release nogil;
      std::unique_lock<std::mutex> lock(sh.mu);
      sh.cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return sh.finished; });
      finished = sh.finished;
      reports.swap(sh.reports);
    }
    if (!interrupted && PyErr_CheckSignals() != 0) {
      // KeyboardInterrupt (or whatever the handler raised): stop at the next boundary.
      PyErr_Clear();
      interrupted = true;
      request_stop(SIGINT);
    }
    for (const Report& r : reports) {
      if (callback.is_none() || callback_error) break;
      try {
        callback(r.done, r.total, r.status);
      } catch (py::error_already_set& e) {
        callback_error.emplace(std::move(e));  // stop cleanly, then re-raise it
        request_stop(SIGINT);
      }
    }
    if (finished) break;
  }
  {
    py::gil_scoped_release nogil;
    worker.join();
  }
  clear_stop();
  if (sh.error) std::rethrow_exception(sh.error);
  if (callback_error) throw std::move(*callback_error);
  return py::make_tuple(sh.rc, interrupted);
}

namespace {

RunOptions quiet_options(const std::string& out, int threads) {
  RunOptions o;
  o.out_dir = out;
  o.quiet = true;  // run.log has every line; progress goes to the callback
  o.print_summary = false;
  o.threads = threads;
  return o;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def(
      "default_out_dir", [] { return default_out_dir(); },
      "grangas-out/<YYYYmmdd-HHMMSS> (a free name), as `grangas run` without --out");
  m.def(
      "check_out_dir", [](const std::string& dir) { check_out_dir(dir, true); }, py::arg("dir"),
      "InputError (the CLI's message) if DIR already holds a run");
  m.def(
      "run_simulation",
      [](const std::string& toml_text, const std::string& out, const py::object& callback,
         int threads) {
        const Config config = parse_config(toml_text);
        return drive([&config](RunOptions& o) { return run_simulation(config, o); },
                     quiet_options(out, threads), callback);
      },
      py::arg("toml_text"), py::arg("out"), py::arg("callback") = py::none(),
      py::arg("threads") = 0,
      "run_simulation of run/run.hpp; returns (exit code, interrupted by Ctrl-C)");
  m.def(
      "resume_simulation",
      [](const std::string& dir, const py::object& callback, int threads) {
        (void)load_run_config(dir);  // InputError before the thread starts
        return drive([](RunOptions& o) { return resume_simulation(o); },
                     quiet_options(dir, threads), callback);
      },
      py::arg("dir"), py::arg("callback") = py::none(), py::arg("threads") = 0,
      "resume_simulation of run/run.hpp; returns (exit code, interrupted by Ctrl-C)");
  m.def(
      "analyze_run",
      [](const std::string& dir, const std::string& out, const std::vector<std::string>& sets) {
        AnalyzeOptions o;
        o.out_dir = out;
        o.overrides = sets;
        o.quiet = true;
        AnalyzeResult r;
        {
          py::gil_scoped_release nogil;  // seconds of sampling; InputError crosses as usual
          r = analyze_run(dir, o);
        }
        return r.out_dir.string();
      },
      py::arg("dir"), py::arg("out") = std::string(),
      py::arg("overrides") = std::vector<std::string>{},
      "analyze_run of run/analyze.hpp (`grangas analyze`); returns the output directory");
}

}  // namespace grangas::python
