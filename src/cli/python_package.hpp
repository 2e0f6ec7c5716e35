// cli/python_package.hpp — runs the plotting package `grangas_plots` (python/grangas_plots) with
// the Python that CMake found (GRANGAS_PYTHON_EXECUTABLE; $GRANGAS_PYTHON overrides it) for
// `grangas figures` and `grangas reproduce`. The figures import the package `grangas`, so its
// directory goes on PYTHONPATH too: <exe dir>/../GRANGAS_PYTHON_INSTALL_DIR when installed, else
// the build tree's GRANGAS_PYTHON_BUILD_DIR (compile definitions, src/cli/CMakeLists.txt).
//
// The package is looked up in this order: $GRANGAS_PLOTS_PATH (a directory holding
// grangas_plots/), <executable dir>/../share/grangas/python (an installed tree), and the source
// tree the executable was built from (GRANGAS_PYTHON_SOURCE_DIR, a compile definition). The
// example configurations are found the same way ($GRANGAS_EXAMPLES_PATH, ../share/grangas/examples,
// GRANGAS_EXAMPLES_SOURCE_DIR).
#pragma once
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/exit_codes.hpp"

extern char** environ;

namespace grangas::cli::python {

inline constexpr const char* kModule = "grangas_plots";

inline std::string interpreter() {
  const char* env = std::getenv("GRANGAS_PYTHON");
  return env != nullptr && *env != '\0' ? env : GRANGAS_PYTHON_EXECUTABLE;
}

// The running executable (/proc/self/exe resolved), for launching runs of the same binary.
inline std::filesystem::path executable() {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("/proc/self/exe") : p;
}

// The first of $env_var, <exe dir>/../share/grangas/<installed>, built_in that contains `probe`.
inline std::optional<std::filesystem::path> locate(const char* env_var, const char* installed,
                                                   const char* built_in, const char* probe) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv(env_var); env != nullptr && *env != '\0') {
    candidates.emplace_back(env);
  }
  candidates.push_back(executable().parent_path() / ".." / "share" / "grangas" / installed);
  candidates.emplace_back(built_in);
  std::error_code ec;
  for (const fs::path& c : candidates) {
    if (fs::exists(c / probe, ec)) return fs::weakly_canonical(c, ec);
  }
  return std::nullopt;
}

inline std::filesystem::path package_root() {
  auto p = locate("GRANGAS_PLOTS_PATH", "python", GRANGAS_PYTHON_SOURCE_DIR,
                  "grangas_plots/__main__.py");
  if (!p) {
    throw InputError(std::string("cannot find the plotting package grangas_plots (looked in "
                                 "$GRANGAS_PLOTS_PATH, ../share/grangas/python and ") +
                     GRANGAS_PYTHON_SOURCE_DIR + ")");
  }
  return *p;
}

inline std::filesystem::path examples_root() {
  auto p =
      locate("GRANGAS_EXAMPLES_PATH", "examples", GRANGAS_EXAMPLES_SOURCE_DIR, "paper/quick.toml");
  if (!p) {
    throw InputError(std::string("cannot find the example configurations (looked in "
                                 "$GRANGAS_EXAMPLES_PATH, ../share/grangas/examples and ") +
                     GRANGAS_EXAMPLES_SOURCE_DIR + ")");
  }
  return *p;
}

// Runs `<interpreter> -m grangas_plots ARGS...` with the package on PYTHONPATH and returns
// its exit code (128 + signal if it was killed). Throws if the interpreter cannot be started.
// While it runs, this process ignores SIGINT: Ctrl-C reaches the whole foreground group, and
// Python (and the runs it launched, which checkpoint first) decide how to stop; the child gets
// the default SIGINT disposition back.
inline int run_module(const std::vector<std::string>& args) {
  const std::string python = interpreter();
  if (access(python.c_str(), X_OK) != 0) {
    throw std::runtime_error(python +
                             " not found: the figures need Debian's python3 with "
                             "python3-matplotlib, python3-h5py and python3-numpy "
                             "(scripts/install-deps.sh)");
  }
  const std::string root = package_root().string();
  std::vector<std::string> env;
  std::string python_path = "PYTHONPATH=" + root;
  const std::filesystem::path installed =
      executable().parent_path() / ".." / GRANGAS_PYTHON_INSTALL_DIR / "grangas";
  std::error_code ec;
  if (std::filesystem::exists(installed / "__init__.py", ec)) {
    python_path += ":" + std::filesystem::weakly_canonical(installed.parent_path(), ec).string();
  } else if (std::filesystem::is_directory(GRANGAS_PYTHON_BUILD_DIR, ec)) {
    python_path += std::string(":") + GRANGAS_PYTHON_BUILD_DIR;
  }
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    if (entry.rfind("PYTHONPATH=", 0) == 0) {
      if (entry.size() > 11) python_path += ":" + entry.substr(11);
    } else if (entry.rfind("PYTHONDONTWRITEBYTECODE=", 0) != 0) {
      env.push_back(entry);
    }
  }
  env.push_back(python_path);
  env.push_back("PYTHONDONTWRITEBYTECODE=1");  // no __pycache__ in the source tree

  std::vector<std::string> argv_s = {python, "-m", kModule};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv, envp;
  for (std::string& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  for (std::string& s : env) envp.push_back(s.data());
  envp.push_back(nullptr);

  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGINT, &ignore, &previous);

  pid_t pid = 0;
  const int rc = posix_spawn(&pid, python.c_str(), nullptr, &attr, argv.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    sigaction(SIGINT, &previous, nullptr);
    throw std::runtime_error(std::string("cannot start ") + python + ": " + std::strerror(rc));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      sigaction(SIGINT, &previous, nullptr);
      throw std::runtime_error("waitpid failed: " + std::string(std::strerror(errno)));
    }
  }
  sigaction(SIGINT, &previous, nullptr);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return interrupted_exit_code(WTERMSIG(status));
  return kExitFailure;
}

}  // namespace grangas::cli::python
