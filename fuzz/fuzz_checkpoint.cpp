// fuzz/fuzz_checkpoint.cpp — the checkpoint reader on arbitrary bytes: decode or InputError,
// with every count checked against the bytes left (no allocation beyond the input). Inputs
// whose first byte is odd are wrapped in a valid header (right length and checksum) so that
// the fuzzer reaches the payload decoder instead of stopping at the checksum. A decoded
// checkpoint must encode back to the same bytes, and the meaning checks
// (run/checkpoint_checks.hpp) must accept or refuse it with InputError, never crash.
//
// Structured mutations: a decoded checkpoint that passes the meaning checks is
// changed in one way that makes no sense — data-set count far beyond the config, a NaN or
// infinite coordinate, a particle outside the box, two spheres on top of each other, one
// particle too many, time before the start — re-encoded with a valid checksum, decoded again,
// and must then be refused: otherwise the target aborts.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>

#include "core/byte_codec.hpp"
#include "core/errors.hpp"
#include "io/config.hpp"
#include "run/checkpoint.hpp"
#include "run/checkpoint_checks.hpp"
#include "run/plan.hpp"

namespace {

using grangas::ReplicaState;

// The mutation `kind` (0..6) applied to particle `i`; false if it does not apply.
bool mutate(ReplicaState& s, int kind, size_t i, double box) {
  const size_t n = s.pos.size();
  if (n < 2) return false;
  i %= n;
  switch (kind) {
    case 0:
      s.data_sets += 100000;
      return true;
    case 1:
      s.pos[i].y = std::numeric_limits<double>::quiet_NaN();
      return true;
    case 2:
      s.vel[i].z = std::numeric_limits<double>::infinity();
      return true;
    case 3:
      s.pos[i].x = box + 0.5;
      return true;
    case 4:
      s.pos[(i + 1) % n] = s.pos[i];
      return true;
    case 5:
      s.pos.push_back(s.pos[i]);
      s.vel.push_back(s.vel[i]);
      return true;
    case 6:
      s.time = -1.0;
      return true;
    default:
      return false;
  }
}

// Meaning checks against the checkpoint's own configuration; true = accepted.
bool meaningful(const ReplicaState& s) {
  const grangas::Config config = grangas::parse_config(s.config_toml);
  const grangas::RunPlan plan = grangas::make_plan(config);
  grangas::check_checkpoint_meaning(s, config, plan, s.replica);
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (size > 0 && (data[0] & 1u)) {
    const std::string body = bytes.substr(1);
    grangas::codec::Writer h;
    h.bytes() = "GRGSCKPT";
    h.u32(grangas::kCheckpointVersion);
    h.u32(32);
    h.u64(body.size());
    h.u64(grangas::codec::fnv1a64(body));
    bytes = h.bytes() + body;
  }
  ReplicaState s;
  try {
    s = grangas::decode_checkpoint(bytes, "fuzz");
  } catch (const grangas::InputError&) {
    return 0;
  }
  if (grangas::encode_checkpoint(s) != bytes) std::abort();
  try {
    if (!meaningful(s)) return 0;
  } catch (const grangas::InputError&) {
    return 0;
  }
  // A meaningful checkpoint: every structured mutation of it must be refused.
  const double box = grangas::make_plan(grangas::parse_config(s.config_toml)).box_length;
  const uint64_t h = grangas::codec::fnv1a64(bytes);
  for (int kind = 0; kind < 7; ++kind) {
    ReplicaState m = s;
    if (!mutate(m, kind, size_t(h >> 8), box)) continue;
    const ReplicaState back = grangas::decode_checkpoint(grangas::encode_checkpoint(m), "fuzz");
    try {
      meaningful(back);
    } catch (const grangas::InputError&) {
      continue;  // refused, as it must be
    }
    std::abort();  // nonsense accepted
  }
  return 0;
}
