// cli/command.hpp — how a subcommand plugs into the `grangas` executable.
//
// Each subcommand lives in its own command_<name>.cpp and exposes one
// registration function: it adds a CLI11 subcommand to the app and returns the
// action to run when that subcommand was chosen. To add a command, write the
// file, declare its function below, and list it in main.cpp's registry and in
// CMakeLists.txt.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

#include "core/exit_codes.hpp"

namespace grangas::cli {

// Exit codes of the executable: core/exit_codes.hpp.
using grangas::kExitCollapse;
using grangas::kExitFailure;
using grangas::kExitInputError;
using grangas::kExitOk;

struct Command {
  CLI::App* app = nullptr;   // the subcommand; parsed() tells whether it was chosen
  std::function<int()> run;  // runs after parsing; returns the exit code; may throw
};

using CommandRegistrar = Command (*)(CLI::App& parent);

Command add_run_command(CLI::App& parent);
Command add_sweep_command(CLI::App& parent);
Command add_theory_command(CLI::App& parent);
Command add_figures_command(CLI::App& parent);
Command add_reproduce_command(CLI::App& parent);
Command add_analyze_command(CLI::App& parent);
Command add_dsmc_command(CLI::App& parent);

}  // namespace grangas::cli
