// cli/main.cpp — the `grangas` executable: subcommand dispatch and error -> exit code mapping.
//
// Errors become one line on stderr, "grangas: error: ...", with exit code 2 for
// bad input (InputError or a bad command line), 3 for inelastic collapse, 1 otherwise.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "cli/command.hpp"
#include "core/errors.hpp"
#include "io/build_info.hpp"
#include "io/error_text.hpp"
#include "run/allocator.hpp"

namespace {

std::string one_line(std::string text) {
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// CLI11 quotes the arguments it refuses whole: cut each long one (or its value after '=') to
// io/error_text's ~80 characters.
std::string cap_arguments(std::string message, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string_view arg(argv[i]);
    for (std::string_view part : {arg, arg.substr(std::min(arg.size(), arg.find('=') + 1))}) {
      if (part.size() <= grangas::kMaxQuoted) continue;
      const std::string cut = grangas::quote_value(part);
      for (size_t at; (at = message.find(part)) != std::string::npos;)
        message.replace(at, part.size(), cut);
    }
  }
  return message;
}

int report(std::string_view kind, const std::string& message, int code) {
  fmt::print(stderr, "grangas: {}{}\n", kind, one_line(message));
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace grangas::cli;
  grangas::use_run_allocator_settings();  // every command, as every run entry point
  CLI::App app{
      "grangas: event-driven simulation of a heated granular gas (Moon, Shattuck & "
      "Swift, PRE 64, 031303, 2001)",
      "grangas"};
  const grangas::BuildInfo& build = grangas::build_info();
  app.set_version_flag("--version", fmt::format("grangas {} (commit {}, {}, {})", build.version,
                                                build.commit, build.compiler, build.build_type));
  app.require_subcommand(1);
  app.footer("Run 'grangas COMMAND --help' for the options of a command.");

  // One line per subcommand; each lives in its own command_<name>.cpp.
  const CommandRegistrar registry[] = {
      add_run_command,
      add_sweep_command,
      add_theory_command,
      add_figures_command,
      add_reproduce_command,
      add_analyze_command,
      add_dsmc_command,
  };
  std::vector<Command> commands;
  for (CommandRegistrar add : registry) commands.push_back(add(app));

  // CLI11 would only say "A subcommand is required"; name the stray word instead.
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const Command& c : commands) {
      known = known || c.app->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + c.app->get_name();
    }
    if (!known) {
      return report(
          "error: ",
          fmt::format("unknown command '{}' (commands: {})", grangas::quote_value(argv[1]), names),
          kExitInputError);
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    return report(
        "error: ", fmt::format("{} (see 'grangas --help')", cap_arguments(e.what(), argc, argv)),
        kExitInputError);
  }

  try {
    for (const Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
    return report("error: ", "no command given (see 'grangas --help')", kExitInputError);
  } catch (const grangas::InputError& e) {
    return report("error: ", e.what(), kExitInputError);
  } catch (const grangas::CollapseError& e) {
    return report("error: ", e.what(), kExitCollapse);
  } catch (const std::exception& e) {
    return report("error: ", e.what(), kExitFailure);
  }
}
