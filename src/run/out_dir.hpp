// run/out_dir.hpp — the run-directory policy of everything that makes one (`grangas run`,
// `grangas dsmc`, grangas.run from Python): the default name, and the refusal of a directory
// that already holds a run (bad input, exit 2).
#pragma once
#include <string>
#include <string_view>

namespace grangas {

// ./grangas-out/<prefix><YYYYmmdd-HHMMSS>, with -2, -3, ... if that second is taken.
std::string default_out_dir(std::string_view prefix = "");

// True if `dir` holds nothing of a run but the config.toml being run (as `grangas sweep
// --slurm` prepares them): `grangas run DIR/config.toml --out DIR` is then a fresh run.
bool is_prepared_dir(const std::string& dir, const std::string& config_path);

// Throws InputError if `dir` is not a directory or holds a run's files. `resume_hint`
// adds "or continue it with 'grangas run --resume DIR'" to the message.
void check_out_dir(const std::string& dir, bool resume_hint);

}  // namespace grangas
