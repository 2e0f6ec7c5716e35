// fuzz/fuzz_checkpoint.cpp — the checkpoint reader on arbitrary bytes: decode or InputError,
// with every count checked against the bytes left (no allocation beyond the input). Inputs
// whose first byte is odd are wrapped in a valid header (right length and checksum) so that
// the fuzzer reaches the payload decoder instead of stopping at the checksum. A decoded
// checkpoint must encode back to the same bytes, and the meaning checks
// (run/checkpoint_checks.hpp) must accept or refuse it with InputError, never crash.
//
// Structured mutations: a decoded checkpoint that passes the meaning checks is changed in one
// way that makes no sense — data-set count far beyond the config, a NaN or infinite
// coordinate, a particle outside the box, two spheres on top of each other, one particle too
// many, time before the start; a collision or approach-speed counter of 2^62, a data-set T of
// 1e300, a NaN equilibration T, an energy the counters do not balance, a kick too many, a
// sampler row that is not the record's (these without the engine state, so that the counter
// bounds alone must refuse them); a running kinetic energy in the engine state that is not
// its particles' — re-encoded with a valid checksum, decoded again, and must then be refused:
// otherwise the target aborts. Then one byte of the engine state, chosen by the input, is
// changed under a valid checksum: the checkpoint is refused, or its engine continues its
// interrupted call with a progress watchdog — never a crash or a loop (libFuzzer's timeout).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "core/byte_codec.hpp"
#include "core/errors.hpp"
#include "engine/engine.hpp"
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
    case 13: {  // the engine state's running kinetic energy: its exponent byte (u32 x 4,
                // f64 x 2, u32 K, K species of 2 f64, then t and ke)
      if (s.engine_state.size() < 36) return false;
      uint32_t k = 0;
      std::memcpy(&k, s.engine_state.data() + 32, 4);
      const size_t top = 44 + 16 * size_t(k) + 7;
      if (k > 255 || s.engine_state.size() <= top) return false;
      s.engine_state[top] = char(s.engine_state[top] ^ 0x10);
      return true;
    }
    default:
      break;
  }
  // Counters and records, checked without the engine state (whose own counters would differ).
  s.engine_state.clear();
  switch (kind) {
    case 7:
      s.stats.collisions = uint64_t(1) << 62;
      return true;
    case 8:
      s.stats.approach_speed[i % s.stats.approach_speed.size()] = uint64_t(1) << 62;
      return true;
    case 9:
      if (s.sets.empty()) return false;
      s.sets[i % s.sets.size()].temperature = 1e300;
      return true;
    case 10:
      s.eq.result.temperature = std::numeric_limits<double>::quiet_NaN();
      return true;
    case 11:
      if (!(s.stats.dissipated_energy > 0)) return false;
      s.stats.dissipated_energy *= 1.01;
      return true;
    case 12:
      s.stats.kicks += 1;
      return true;
    case 14:
      if (s.sets.empty() || s.sampler.curves.size() < 2 || s.sampler.curves[1].empty())
        return false;
      s.sampler.curves[1][0][0] *= 1.001;
      return true;
    default:
      return false;
  }
}

constexpr int kMutations = 15;

// One byte of the engine state changed: the engine either refuses the state or continues
// (its interrupted call, or a short advance) and stops on its own: done, StuckError from the
// watchdog, a collapse, or the event budget below.
void continue_damaged_engine(const ReplicaState& s, const grangas::Config& config, size_t at,
                             uint8_t bit) {
  if (s.engine_state.empty()) return;
  std::string state = s.engine_state;
  at %= state.size();
  state[at] = char(state[at] ^ (1u << (bit % 8)));
  grangas::Config rc = config;
  rc.run.seed = s.seed;
  grangas::EngineParams ep = grangas::engine_params(grangas::make_plan(config), rc);
  ep.threads = 1;
  ep.interrupt_every = 1u << 10;
  ep.watch_events = 1u << 16;  // the same watchdog, looked at sooner
  try {
    grangas::Engine eng(ep, state);
    int wakes = 0;  // at most 2^18 events: a looping state must be stopped by the watchdog
    const double target = eng.time() + 1.0;
    eng.advance_to(target, [&wakes] { return ++wakes > 256; });
  } catch (const std::invalid_argument&) {
  } catch (const grangas::StuckError&) {
  } catch (const grangas::CollapseError&) {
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
  for (int kind = 0; kind < kMutations; ++kind) {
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
  continue_damaged_engine(s, grangas::parse_config(s.config_toml), size_t(h >> 16),
                          uint8_t(h >> 4));
  return 0;
}
