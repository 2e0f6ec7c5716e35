// io/progress.cpp — terminal bar or periodic plain lines.
#include "io/progress.hpp"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

namespace grangas {

namespace {

// A terminal is redrawn at most this often (seconds), whatever interval_s says.
constexpr double kTerminalRedraw_s = 0.2;
constexpr int kBarWidth = 24;

Progress::Sink stderr_sink() {
  Progress::Sink s;
  s.out = &std::cerr;
  s.terminal = ::isatty(STDERR_FILENO) != 0;
  winsize ws{};
  if (s.terminal && ::ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) {
    s.width = ws.ws_col;
  }
  s.now_s = [] {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
  };
  return s;
}

std::string format_rate(double per_s) {
  if (!std::isfinite(per_s) || per_s <= 0) return "-";
  if (per_s >= 1e9) return fmt::format("{:.2f}G/s", per_s / 1e9);
  if (per_s >= 1e6) return fmt::format("{:.2f}M/s", per_s / 1e6);
  if (per_s >= 1e3) return fmt::format("{:.2f}k/s", per_s / 1e3);
  return fmt::format("{:.3g}/s", per_s);
}

}  // namespace

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
}

Progress::Progress(std::string label, double total, double interval_s, bool quiet)
    : Progress(std::move(label), total, interval_s, quiet, stderr_sink()) {}

Progress::Progress(std::string label, double total, double interval_s, bool quiet, Sink sink)
    : label_(std::move(label)),
      total_(total),
      interval_s_(interval_s),
      quiet_(quiet || sink.out == nullptr),
      sink_(std::move(sink)) {
  if (!sink_.now_s) sink_.now_s = stderr_sink().now_s;
  start_s_ = sink_.now_s();
  last_emit_s_ = start_s_;
}

Progress::~Progress() {
  // Leave the cursor on a fresh line so that an error message after an aborted
  // run does not land on top of the bar.
  if (line_open_) *sink_.out << '\n' << std::flush;
}

std::string Progress::status_line(double done, std::string_view extra, double now) const {
  const double elapsed = now - start_s_;
  const double frac = total_ > 0 ? std::clamp(done / total_, 0.0, 1.0) : 0.0;
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done) / rate : -1.0;
  std::string line;
  if (sink_.terminal) {
    const int filled = static_cast<int>(std::floor(frac * kBarWidth));
    line = fmt::format("{} [{}{}] {:5.1f}%", label_, std::string(filled, '#'),
                       std::string(kBarWidth - filled, '.'), 100.0 * frac);
  } else {
    line = fmt::format("{}: {:.1f}% ({:.6g}/{:.6g})", label_, 100.0 * frac, done, total_);
  }
  line += fmt::format("  {}  ETA {}", format_rate(rate), format_duration(eta));
  if (!extra.empty()) line += fmt::format("  {}", extra);
  return line;
}

void Progress::emit(double done, std::string_view extra, double now) {
  std::string line = status_line(done, extra, now);
  if (sink_.terminal) {
    // Cut to the width: a wrapped line cannot be redrawn with '\r'.
    const size_t cols = static_cast<size_t>(std::max(sink_.width - 1, 10));
    if (line.size() > cols) line.resize(cols);
    *sink_.out << '\r' << line << "\x1b[K" << std::flush;
    line_open_ = true;
  } else {
    *sink_.out << line << '\n' << std::flush;
  }
  last_emit_s_ = now;
}

void Progress::update(double done, std::string_view extra) {
  if (quiet_ || finished_) return;
  const double now = sink_.now_s();
  const double due = sink_.terminal ? kTerminalRedraw_s : interval_s_;
  if (now - last_emit_s_ < due) return;
  emit(done, extra, now);
}

void Progress::finish(std::string_view extra) {
  if (quiet_ || finished_) return;
  finished_ = true;
  const double now = sink_.now_s();
  const std::string took = fmt::format("done in {}", format_duration(now - start_s_));
  if (sink_.terminal) {
    const int filled = kBarWidth;
    std::string line = fmt::format("{} [{}] 100.0%  {}", label_, std::string(filled, '#'), took);
    if (!extra.empty()) line += fmt::format("  {}", extra);
    *sink_.out << '\r' << line << "\x1b[K\n" << std::flush;
    line_open_ = false;
  } else {
    *sink_.out << fmt::format("{}: {}{}{}\n", label_, took, extra.empty() ? "" : "  ", extra)
               << std::flush;
  }
}

void Progress::interrupt(std::string_view why) {
  if (quiet_ || finished_) return;
  finished_ = true;
  if (line_open_) *sink_.out << '\n';
  line_open_ = false;
  *sink_.out << fmt::format("{}: {}\n", label_, why) << std::flush;
}

}  // namespace grangas
