// run/memory_estimate.cpp — see memory_estimate.hpp.
#include "run/memory_estimate.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>

#include "measure/fft_grid.hpp"
#include "run/plan.hpp"

namespace grangas {

namespace {

// Engine::bytes() per particle without the cell heads, rounded up: docs/performance.md's
// "engine B/particle" (143 elastic, 206 heated on one thread, 225 on two, flat from N = 10^4
// to 10^7, heads included: ~9 and ~4.5 of them at nu = 21.4 %); tests/run/test_plan_checks.cpp
// measured 140, 209 and 228 at N = 20000 and checks the model against the engine. With global kicks
// the kick and batch scratch (pair slots, xi, the flattened copy, the draws made ahead) is ~80
// bytes per particle on one thread and ~100 on more (Engine::release_scratch()); the
// correlation pass runs without it.
constexpr double kEngineElastic = 136, kEngineHeated1 = 210, kEngineHeatedN = 230;
constexpr double kScratch1 = 80, kScratchN = 100;
// The samplers: a snapshot (position, velocity, id: 52 bytes) in the event loop; in the
// correlation pass also the state copies of the exact pair sums and the FFT assignment.
constexpr double kSnapshot = 52, kCorrelationCopies = 104;
constexpr double kFixed = 32.0 * 1024 * 1024;  // libraries, FFTW plans, run.log buffers

// The engine's cell grid (engine.cpp's constructor): cells of ~0.45 particles (0.6 with
// global kicks, then at least 1 + list_skin = 1.3 wide), never below sigma nor above L / 3,
// at most 1023 a side; one 4-byte head per cell.
double cell_head_bytes(const RunPlan& p, bool batches) {
  const double l = p.box_length, density = double(p.n) / (l * l * l);
  double width = std::cbrt((batches ? 0.6 : 0.45) / density);
  if (batches) width = std::max(width, 1.3);
  width = std::max(1.0, std::min(width, l / 3));
  const double m = std::min(std::floor(l / width), 1023.0);
  return 4.0 * m * m * m;
}

bool global_kicks(const RunPlan& p) {
  return p.forced && 2.0 * double(p.kicked) > double(p.n);
}

// The first number of a text file, or nullopt (a missing file, "max").
std::optional<double> number_in(const std::string& file) {
  std::ifstream in(file);
  double v = 0;
  if (in >> v) return v;
  return std::nullopt;
}

// This process's cgroup path for a controller ("" for v2's unified line "0::/path").
std::string cgroup_path(const std::string& controller) {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line)) {
    const size_t a = line.find(':'), b = line.find(':', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string list = line.substr(a + 1, b - a - 1);
    if (controller.empty() ? list.empty()
                           : (',' + list + ',').find(',' + controller + ',') != std::string::npos)
      return line.substr(b + 1);
  }
  return {};
}

// Room left under the cgroup limit: the limit file and its usage, in the process's own group
// or (inside a container that shows its group as the root) at the mount's top.
std::optional<double> cgroup_room() {
  // A limit this large is "no limit" (v1 writes 2^63 rounded down to a page).
  constexpr double kNoLimit = 4.0e18;
  std::optional<double> best;
  auto consider = [&](const std::string& dir, const char* limit, const char* usage) {
    const auto l = number_in(dir + "/" + limit);
    if (!l || !(*l < kNoLimit)) return;
    const double room = std::max(0.0, *l - number_in(dir + "/" + usage).value_or(0.0));
    if (!best || room < *best) best = room;
  };
  const std::string v2 = "/sys/fs/cgroup" + cgroup_path("");
  consider(v2, "memory.max", "memory.current");
  const std::string v1 = "/sys/fs/cgroup/memory";
  consider(v1 + cgroup_path("memory"), "memory.limit_in_bytes", "memory.usage_in_bytes");
  consider(v1, "memory.limit_in_bytes", "memory.usage_in_bytes");
  return best;
}

}  // namespace

double estimate_engine_bytes(const RunPlan& p, unsigned engine_threads) {
  const bool batches = global_kicks(p);
  const double per = !p.forced            ? kEngineElastic
                     : engine_threads > 1 ? kEngineHeatedN
                                          : kEngineHeated1;
  return double(p.n) * per + cell_head_bytes(p, batches);
}

MemoryEstimate estimate_memory(const Config& c, const RunPlan& p, unsigned replicas_at_once,
                               unsigned engine_threads) {
  MemoryEstimate m;
  const double n = double(p.n);
  m.engine = estimate_engine_bytes(p, engine_threads);
  const double scratch = global_kicks(p) ? n * (engine_threads > 1 ? kScratchN : kScratch1) : 0.0;
  const measure::MeasureParams& mp = c.measure;
  const double r_max = mp.r_max > 0 ? mp.r_max : std::min(30.0, p.box_length / 2);
  double correlation_pass = 0;
  if (mp.correlations) {
    // As measure/velocity_correlation.cpp: a grid only when the exact range stops below r_max.
    if (std::min(mp.exact_range, p.box_length / 2) < r_max) {
      const double g_min = std::ceil(p.box_length / mp.fft_spacing - 1e-9);
      // fft_friendly_size takes an int; a grid beyond that is beyond any memory anyway.
      const double g = g_min < 1e9 ? double(measure::fft_friendly_size(int(g_min))) : g_min;
      m.fft_grid = 4.0 * 2.0 * g * g * (std::floor(g / 2) + 1);
    }
    correlation_pass = m.engine - scratch + n * kCorrelationCopies + m.fft_grid;
  }
  m.replica = std::max(m.engine + n * kSnapshot, correlation_pass);
  m.replicas_at_once = std::max(1u, replicas_at_once);
  m.total = m.replica * m.replicas_at_once + kFixed;
  return m;
}

MachineMemory machine_memory() {
  MachineMemory out;
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit) {
    if (key == "MemAvailable:") {
      out.available = kb * 1024.0;
      out.source = "MemAvailable";
      break;
    }
  }
  if (out.available <= 0) {
    const long pages = sysconf(_SC_AVPHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    if (pages > 0 && size > 0) {
      out.available = double(pages) * double(size);
      out.source = "free memory (sysconf)";
    }
  }
  if (const auto room = cgroup_room(); room && (out.available <= 0 || *room < out.available)) {
    out.available = *room;
    out.source = "room under the cgroup memory limit";
  }
  return out;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000 && u < 6) {
    bytes /= 1000;
    ++u;
  }
  return fmt::format("{:.3g} {}", bytes, units[u]);
}

}  // namespace grangas
