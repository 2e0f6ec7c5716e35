// run/analyze.hpp — re-measuring a finished run from its stored snapshots (`grangas analyze`,
// grangas.analyze in Python; docs/formats.md).
//
// analyze_run reads DIR/config.toml and DIR/trajectory.h5 (written with output.snapshots =
// true; with run.replicas = R > 1 the replicas' DIR/replica-k/trajectory.h5, pooled in replica
// order as the run pools them), applies the overrides (only [measure] keys: anything else would
// describe another simulation), feeds every frame to a measure::Sampler in the run's summation
// order and writes results.h5 and summary.json into the output directory (default
// DIR/analysis), both atomically. The summary keeps the run's own fields (temperature,
// collision frequency, pressure, events, theory, ...) from DIR/summary.json and replaces the
// measurement keys; an "analysis" object records the source and the overrides. DIR's own files
// are never written. Bad input (a non-measure key, a value out of range, no trajectory, a
// damaged one, an output directory that holds a run) throws InputError with one line, before
// anything is written.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace grangas {

struct AnalyzeOptions {
  std::filesystem::path out_dir;       // where results.h5 and summary.json go; empty: DIR/analysis
  std::vector<std::string> overrides;  // "measure.key=value", applied in order after config.toml
  bool quiet = false;                  // no progress bar on the terminal
};

struct AnalyzeResult {
  std::filesystem::path out_dir;                    // where the results were written
  std::vector<std::filesystem::path> trajectories;  // absolute, in pooling order
  std::size_t frames = 0;                           // frames measured
};

AnalyzeResult analyze_run(const std::filesystem::path& dir, const AnalyzeOptions& options = {});

}  // namespace grangas
