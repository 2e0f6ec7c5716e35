// io/progress.hpp — progress reporting for long runs.
//
// On a terminal: one line with a bar, percentage, rate and ETA, redrawn in place
// at most ~5 times per second. Elsewhere (a log file, a batch job): one plain
// line every `interval_s` seconds, so logs stay readable and small.
#pragma once
#include <functional>
#include <ostream>
#include <string>
#include <string_view>

namespace grangas {

// "42s", "3m07s", "2h05m"; "?" for negative or non-finite values.
std::string format_duration(double seconds);

class Progress {
 public:
  // Where and how to report; the default constructor of Progress fills this from
  // stderr, isatty(2), the terminal width and std::chrono::steady_clock.
  struct Sink {
    std::ostream* out = nullptr;
    bool terminal = false;
    int width = 80;                 // terminal columns; the line is cut to fit
    std::function<double()> now_s;  // monotonic seconds
  };

  // `total` is the amount of work (any unit: collisions, data sets, ...); `quiet`
  // silences everything.
  Progress(std::string label, double total, double interval_s, bool quiet);
  Progress(std::string label, double total, double interval_s, bool quiet, Sink sink);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Reports that `done` of `total` is finished; `extra` (e.g. "T = 1.003") is
  // appended to the line. Cheap when nothing is due, so it may be called often.
  void update(double done, std::string_view extra = {});
  // Final line (100%, elapsed time); further updates are ignored.
  void finish(std::string_view extra = {});
  // The work stopped before the end: ends the line with `why` (never "done").
  void interrupt(std::string_view why);

 private:
  std::string status_line(double done, std::string_view extra, double now) const;
  void emit(double done, std::string_view extra, double now);

  std::string label_;
  double total_;
  double interval_s_;
  bool quiet_;
  Sink sink_;
  double start_s_ = 0;
  double last_emit_s_ = 0;
  bool line_open_ = false;  // terminal: a line is drawn without its newline
  bool finished_ = false;
};

}  // namespace grangas
