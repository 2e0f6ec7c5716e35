// run/checkpoint.hpp — the checkpoint file of one replica (format in docs/restart.md).
//
//   header (32 bytes, little-endian): magic "GRGSCKPT", u32 version, u32 header size (32),
//   u64 payload length, u64 FNV-1a 64 checksum of the payload; then the payload (ReplicaState).
//
// A checksum mismatch, a wrong length (truncation), a bad magic or version, or a field that
// does not decode is a corrupt checkpoint: decode_checkpoint throws InputError naming why.
// Files: checkpoint.bin (newest) and checkpoint.prev.bin (the one before); writing rotates
// the newest to .prev first, so one good checkpoint survives any single damaged file.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "run/replica_state.hpp"

namespace grangas {

// Version 2 adds the engine's whole state, so that a checkpoint can be taken mid-interval;
// version 1 files (taken at boundaries) are still read.
// Version 3 adds the approach-speed histogram, the TC counter and the data-set times.
// Version 4 adds the protocol state (free cooling's samples).
inline constexpr uint32_t kCheckpointVersion = 4;
inline constexpr const char* kCheckpointFile = "checkpoint.bin";
inline constexpr const char* kCheckpointPrevFile = "checkpoint.prev.bin";

std::string encode_checkpoint(const ReplicaState& s);
// `source` names the file in error messages. Throws InputError if the bytes are not a
// complete, intact checkpoint; never reads out of bounds or allocates beyond the input size.
ReplicaState decode_checkpoint(std::string_view bytes, const std::string& source);

struct LoadedCheckpoint {
  ReplicaState state;
  std::filesystem::path file;         // the file it came from
  bool newest_ok = true;              // false: checkpoint.bin was corrupt, .prev was used
  std::vector<std::string> warnings;  // one line per refused file
};

// The newest intact checkpoint in `dir`: checkpoint.bin, else checkpoint.prev.bin.
// nullopt if neither exists; InputError if files exist but none is intact. `check` (e.g.
// check_checkpoint_meaning) may throw InputError to refuse a decoded file as well.
// previous_only: checkpoint.prev.bin alone (the fallback of run_with_fallback).
std::optional<LoadedCheckpoint> load_checkpoint(
    const std::filesystem::path& dir, const std::function<void(const ReplicaState&)>& check = {},
    bool previous_only = false);

// Runs `run` from `resume`. If the engine's watchdog finds the state stuck (StuckError: a
// damaged checkpoint that passed every check) and it came from checkpoint.bin, logs one
// warning line and runs again from checkpoint.prev.bin (`previous` loads it, checked); the
// damaged newest file is then overwritten, never rotated into .prev. Stuck with nothing to
// fall back to is an InputError naming the file; stuck on a fresh start is rethrown (a bug).
using ReplicaRunner = std::function<ReplicaState(std::optional<LoadedCheckpoint>)>;
ReplicaState run_with_fallback(std::optional<LoadedCheckpoint> resume,
                               const std::function<std::optional<LoadedCheckpoint>()>& previous,
                               const ReplicaRunner& run,
                               const std::function<void(const std::string&)>& log);

// Writes checkpoints of one replica into `dir`, keeping the previous one.
class CheckpointWriter {
 public:
  // newest_ok: whether dir's current checkpoint.bin is intact (it is only rotated to .prev if
  // so, so that a damaged file never replaces the good previous one).
  CheckpointWriter(std::filesystem::path dir, bool newest_ok)
      : dir_(std::move(dir)), newest_ok_(newest_ok) {}
  // With `eng`, the engine state (and, if `particles`, the positions and velocities by id)
  // are streamed from the engine into the file instead of taken from s.engine_state, s.pos
  // and s.vel: no copy of the state is ever held (~300 bytes per particle at the peak
  // before). The file is the same, byte for byte, as encode_checkpoint of s with those fields
  // filled from the engine (save_state; state_by_id if `particles`).
  // rotate = false: checkpoint.bin is replaced and .prev kept (the newest file holds a resumed
  // state not yet proven to make progress, which must never push out the previous one).
  void write(const ReplicaState& s, const Engine* eng = nullptr, bool particles = true,
             bool rotate = true);

 private:
  std::filesystem::path dir_;
  bool newest_ok_;
};

}  // namespace grangas
