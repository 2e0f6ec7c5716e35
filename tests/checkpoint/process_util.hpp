// checkpoint/process_util.hpp — test helpers: run the grangas binary (waiting, or in the
// background to signal it), read files, compare run outputs without wall-clock fields.
#pragma once
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "util/test_util.hpp"  // fresh_run_dir, the fixture of these tests

namespace grangas::testing_util {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

using Env = std::vector<std::pair<std::string, std::string>>;

// Starts `args` (argv[0] = the binary) with stdout/stderr to `log` and `env` added to its
// environment; returns the pid.
inline pid_t spawn(const std::vector<std::string>& args, const fs::path& log, const Env& env = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
    FILE* f = std::fopen(log.c_str(), "a");
    if (f) {
      ::dup2(fileno(f), 1);
      ::dup2(fileno(f), 2);
    }
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

// Exit code, or 128 + signal if it was killed.
inline int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

inline int run(const std::vector<std::string>& args, const fs::path& log, const Env& env = {}) {
  return wait_exit(spawn(args, log, env));
}

// Polls until `p` exists (true) or the process ended / the time ran out (false).
inline bool wait_for_file(const fs::path& p, pid_t pid, double seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds) {
    std::error_code ec;
    if (fs::exists(p, ec)) return true;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;  // reaped: caller must not wait
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// summary.json without the wall-clock fields.
inline nlohmann::json physics(const fs::path& summary) {
  nlohmann::json j = nlohmann::json::parse(slurp(summary));
  for (const char* k : {"wall_seconds", "events_per_second", "collisions_per_second"})
    j["events"].erase(k);
  return j;
}

// Every dataset of an HDF5 file as raw bytes, by path (attributes, which hold wall times in
// /run, are left out).
inline std::map<std::string, std::string> h5_datasets(const fs::path& file) {
  std::map<std::string, std::string> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  auto visit = [](hid_t obj, const char* name, const H5O_info_t* info, void* data) -> herr_t {
    if (info->type != H5O_TYPE_DATASET) return 0;
    auto& m = *static_cast<std::map<std::string, std::string>*>(data);
    const hid_t d = H5Dopen2(obj, name, H5P_DEFAULT);
    const hid_t type = H5Dget_type(d);
    const hid_t space = H5Dget_space(d);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    if (H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type)) {
      std::vector<char*> s(size_t(n), nullptr);
      H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data());
      std::string all;
      for (char* c : s) all += std::string(c ? c : "") + '\0';
      H5Dvlen_reclaim(type, space, H5P_DEFAULT, s.data());
      m[name] = all;
    } else {
      std::string bytes(size_t(n) * H5Tget_size(type), '\0');
      H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
      m[name] = bytes;
    }
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(d);
    return 0;
  };
  H5Ovisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, visit, &out);
  H5Fclose(f);
  return out;
}

}  // namespace grangas::testing_util
