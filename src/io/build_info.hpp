// io/build_info.hpp — what built this binary: the version and the source commit, written into
// every summary.json, results.h5 and H5MD file so that a number can be traced to its code.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace grangas {

struct BuildInfo {
  const char* version;     // project version (CMakeLists.txt)
  const char* commit;      // `git describe --always --dirty` of the source tree, or "unknown"
  const char* compiler;    // compiler id and version
  const char* build_type;  // CMAKE_BUILD_TYPE
};

// Generated at build time (cmake/GrangasBuildInfo.cmake).
const BuildInfo& build_info();

// {"version", "commit", "compiler", "build_type"}: the "provenance" block of summary.json.
inline nlohmann::json build_info_json() {
  const BuildInfo& b = build_info();
  return {{"version", b.version}, {"commit", b.commit}, {"compiler", b.compiler},
          {"build_type", b.build_type}};
}

// "0.1.0 (commit 1a2b3c4d5e6f)": the creator version of the H5MD files.
inline std::string creator_version() {
  return std::string(build_info().version) + " (commit " + build_info().commit + ")";
}

}  // namespace grangas
