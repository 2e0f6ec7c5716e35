// run/out_dir.cpp — see out_dir.hpp.
#include "run/out_dir.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <ctime>
#include <filesystem>

#include "core/errors.hpp"

namespace grangas {

namespace {
namespace fs = std::filesystem;

// Files a finished or interrupted run leaves in its directory (see run/run.hpp);
// finding one means --out points at an earlier run.
constexpr const char* kRunFiles[] = {"config.toml", "summary.json",   "results.h5",
                                     "run.log",     "checkpoint.bin", "checkpoint.prev.bin"};
}  // namespace

std::string default_out_dir(std::string_view prefix) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  const std::string base = fmt::format("grangas-out/{}{:%Y%m%d-%H%M%S}", prefix, local);
  std::string dir = base;
  for (int k = 2; fs::exists(dir); ++k) dir = fmt::format("{}-{}", base, k);
  return dir;
}

bool is_prepared_dir(const std::string& dir, const std::string& config_path) {
  std::error_code ec;
  const fs::path cfg = fs::path(dir) / "config.toml";
  if (config_path.empty() || !fs::equivalent(cfg, config_path, ec)) return false;
  for (const char* name : kRunFiles)
    if (std::string_view(name) != "config.toml" && fs::exists(fs::path(dir) / name, ec))
      return false;
  return true;
}

void check_out_dir(const std::string& dir, bool resume_hint) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return;  // the run driver creates it
  if (!fs::is_directory(st))
    throw InputError(fmt::format("--out '{}' exists and is not a directory", dir));
  for (const char* name : kRunFiles)
    if (fs::exists(fs::path(dir) / name, ec))
      throw InputError(fmt::format(
          "--out '{}' already holds a run ({} exists); choose another directory{}", dir, name,
          resume_hint ? fmt::format(", or continue it with 'grangas run --resume {}'", dir) : ""));
}

}  // namespace grangas
