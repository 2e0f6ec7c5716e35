// dsmc/run_dsmc.cpp — a DSMC run into its directory: config.toml, run.log, summary.json,
// results.h5, each written atomically.
#include "dsmc/run_dsmc.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "dsmc/plan.hpp"
#include "dsmc/simulate.hpp"
#include "io/atomic_file.hpp"
#include "io/progress.hpp"
#include "io/results_h5.hpp"
#include "io/run_dir_lock.hpp"

namespace grangas::dsmc {

namespace {

// The flat numbers of a summary (for results.h5's /run attributes), as run/summary.cpp does.
nlohmann::json flat_scalars(const nlohmann::json& summary) {
  nlohmann::json flat = nlohmann::json::object();
  for (const auto& [k, v] : summary.items()) {
    if (v.is_primitive()) {
      flat[k] = v;
    } else if (v.is_object()) {
      for (const auto& [k2, v2] : v.items())
        if (v2.is_primitive()) flat[k + "." + k2] = v2;
    }
  }
  return flat;
}

}  // namespace

int run_dsmc(const Config& config, const DsmcRunOptions& options) {
  namespace fs = std::filesystem;
  const fs::path dir = options.out_dir;
  make_dsmc_plan(config);      // bad input (InputError) before anything is written
  const RunDirLock lock(dir);  // creates dir; one process per run directory
  const std::string config_text = to_toml(config);
  write_file_atomic(dir / "config.toml", config_text);
  std::ofstream log_file(dir / "run.log", std::ios::app);
  auto log = [&](const std::string& line) {
    log_file << line << '\n';
    log_file.flush();
    if (!options.quiet) std::cerr << line << '\n';
  };
  std::unique_ptr<Progress> bar;
  Callbacks cb;
  cb.log = log;
  cb.progress = [&](double done, double total, const std::string& extra) {
    if (!bar)
      bar = std::make_unique<Progress>("grangas dsmc", total, config.output.progress_seconds,
                                       options.quiet);
    bar->update(done, extra);
  };
  DsmcResult r = simulate_dsmc(config, cb);
  if (bar) bar->finish();
  if (r.summary.contains("warnings"))
    for (const auto& w : r.summary["warnings"]) log(w.get<std::string>());
  if (r.sampler.data_sets() > 0)
    write_results_h5((dir / "results.h5").string(), r.sampler.results(), config_text,
                     flat_scalars(r.summary));
  write_file_atomic(dir / "summary.json", r.summary.dump(2) + "\n");
  log(fmt::format("wrote {}", (dir / "summary.json").string()));
  if (options.print_summary && !options.quiet) std::cout << dsmc_summary_text(r.summary);
  return 0;
}

}  // namespace grangas::dsmc
