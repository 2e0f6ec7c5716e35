// io/final_state.cpp — final.h5 through H5mdWriter (one frame, built in memory; close() writes
// it atomically).
#include "io/final_state.hpp"

#include "io/build_info.hpp"
#include "io/h5md.hpp"

namespace grangas {

void write_final_state(const std::filesystem::path& dir, const Snapshot& snap,
                       const std::string& config_toml, int64_t step) {
  H5mdWriter w = H5mdWriter::in_memory(dir / "final.h5", snap.box_length, snap.pos.size(),
                                       creator_version(), config_toml);
  w.append(snap, step);
  w.close();
}

}  // namespace grangas
