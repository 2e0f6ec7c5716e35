// run/checkpoint.cpp — ReplicaState <-> checkpoint bytes, and the checkpoint files of a
// replica directory (rotation, fallback to the previous file). See checkpoint.hpp.
#include "run/checkpoint.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "core/byte_codec.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"

namespace grangas {

namespace {

namespace fs = std::filesystem;
using codec::Reader;
using codec::Writer;

constexpr char kMagic[8] = {'G', 'R', 'G', 'S', 'C', 'K', 'P', 'T'};
constexpr size_t kHeaderBytes = 32;
// Caps on what a file may ask for (config text, particles: the config's own maximum).
constexpr uint64_t kMaxText = 1 << 20, kMaxParticles = 100'000'000, kMaxSets = 1u << 30;

void put_stats(Writer& w, const EngineStats& s) {
  for (uint64_t v : {s.collisions, s.guarded_collisions, s.cell_crossings, s.stale_events, s.kicks,
                     s.kick_events, s.rebuilds, s.tc_elastic})
    w.u64(v);
  for (uint64_t v : s.approach_speed) w.u64(v);
  for (double v : {s.injected_energy, s.dissipated_energy, s.virial, s.ke_integral}) w.f64(v);
}

// Version 3 added tc_elastic and the approach-speed histogram.
EngineStats get_stats(Reader& r, uint32_t version) {
  EngineStats s;
  for (uint64_t* v : {&s.collisions, &s.guarded_collisions, &s.cell_crossings, &s.stale_events,
                      &s.kicks, &s.kick_events, &s.rebuilds})
    *v = r.u64("engine counters");
  if (version >= 3) {
    s.tc_elastic = r.u64("engine counters");
    for (uint64_t& v : s.approach_speed) v = r.u64("engine counters");
  }
  for (double* v : {&s.injected_energy, &s.dissipated_energy, &s.virial, &s.ke_integral})
    *v = r.f64("engine counters");
  return s;
}

void put_eq(Writer& w, const EquilibrationState& e) {
  w.f64(e.result.strength);
  w.f64(e.result.temperature);
  w.f64(e.result.drift);
  w.f64(e.result.drift_allowed);
  w.boolean(e.result.steady);
  w.i32(e.result.stages);
  w.boolean(e.done);
  w.boolean(e.in_stage);
  w.boolean(e.first_half_done);
  w.f64(e.stage_t0);
  put_stats(w, e.a);
  put_stats(w, e.b);
}

EquilibrationState get_eq(Reader& r, uint32_t version) {
  EquilibrationState e;
  e.result.strength = r.f64("equilibration");
  e.result.temperature = r.f64("equilibration");
  e.result.drift = r.f64("equilibration");
  e.result.drift_allowed = r.f64("equilibration");
  e.result.steady = r.boolean("equilibration");
  e.result.stages = r.i32("equilibration");
  e.done = r.boolean("equilibration");
  if (version >= 2) {
    e.in_stage = r.boolean("equilibration");
    e.first_half_done = r.boolean("equilibration");
    e.stage_t0 = r.f64("equilibration");
    e.a = get_stats(r, version);
    e.b = get_stats(r, version);
  }
  if (e.result.stages < 0 || e.result.stages > 100)
    throw codec::DecodeError("equilibration: stage count out of range");
  return e;
}

constexpr int kThermoFields = 11 + kSpeedBins;
void put_thermo(Writer& w, const Thermo& t) {
  for (double v : {t.temperature, t.mean_temperature, t.collision_frequency, t.pressure,
                   t.injected_rate, t.dissipated_rate, t.momentum, t.time,
                   t.collision_frequency_fast, t.guarded_fraction, t.tc_fraction})
    w.f64(v);
  for (double v : t.approach_speed) w.f64(v);
}
// Version 3 added the set time, the fast collision frequency and the collapse counters.
Thermo get_thermo(Reader& r, uint32_t version) {
  Thermo t;
  for (double* v : {&t.temperature, &t.mean_temperature, &t.collision_frequency, &t.pressure,
                    &t.injected_rate, &t.dissipated_rate, &t.momentum})
    *v = r.f64("data-set records");
  if (version < 3) return t;
  for (double* v : {&t.time, &t.collision_frequency_fast, &t.guarded_fraction, &t.tc_fraction})
    *v = r.f64("data-set records");
  for (double& v : t.approach_speed) v = r.f64("data-set records");
  return t;
}

void put_vecs(Writer& w, const std::vector<Vec3>& v) {
  w.u64(v.size());
  for (const Vec3& x : v)
    for (int d = 0; d < 3; ++d) w.f64(x[d]);
}
std::vector<Vec3> get_vecs(Reader& r, const char* what) {
  std::vector<Vec3> v(r.count(what, 24, kMaxParticles));
  for (Vec3& x : v)
    for (int d = 0; d < 3; ++d) x[d] = r.f64(what);
  return v;
}

// Positions and velocities by id: from the state, or streamed from the engine (no copy).
void put_particles(Writer& w, const ReplicaState& s, const Engine* eng) {
  if (!eng) {  // as they are in s (empty in free cooling's checkpoints)
    put_vecs(w, s.pos);
    put_vecs(w, s.vel);
    return;
  }
  const uint32_t n = eng->size();
  Vec3 r, v;
  for (int pass = 0; pass < 2; ++pass) {  // the positions, then the velocities
    w.u64(n);
    for (uint32_t id = 0; id < n; ++id) {
      eng->particle_by_id(id, r, v);
      for (int d = 0; d < 3; ++d) w.f64(pass == 0 ? r[d] : v[d]);
    }
  }
}

// The payload (format in checkpoint.hpp). With `eng`, the engine state (and the particles if
// `particles`) comes from the engine instead of s.engine_state (and s.pos, s.vel).
void put_payload(Writer& w, const ReplicaState& s, const Engine* eng, bool particles) {
  w.str(s.config_toml);
  w.u32(s.replica);
  w.u32(s.replicas);
  w.u64(s.seed);
  w.u32(s.data_sets);
  w.u32(static_cast<uint32_t>(s.phase));
  put_eq(w, s.eq);
  w.f64(s.t_start);
  put_stats(w, s.start);
  w.f64(s.time);
  w.u64(s.kick_step);
  w.f64(s.strength);
  put_stats(w, s.stats);
  put_particles(w, s, particles ? eng : nullptr);
  if (eng) {
    w.u64(eng->state_bytes());  // the length prefix of w.str(engine state)
    eng->save_state(w);
  } else {
    w.str(s.engine_state);
  }
  w.boolean(s.in_set);
  put_stats(w, s.set_start);
  w.u64(s.sets.size());
  for (const Thermo& t : s.sets) put_thermo(w, t);
  w.u64(s.sampler.curves.size());
  for (const auto& curve : s.sampler.curves) {
    w.u64(curve.size());
    for (const auto& row : curve) w.f64s(row);
  }
  w.f64s(s.sampler.pooled_counts);
  w.f64(s.sampler.pooled_total);
  w.str(s.failure);
  w.i32(s.exit_code);
  w.f64(s.wall_seconds);
  w.u64(s.sequence);
  w.str(s.protocol_state);
}

std::string header(uint64_t length, uint64_t sum) {
  Writer h;
  for (char c : kMagic) h.bytes().push_back(c);
  h.u32(kCheckpointVersion);
  h.u32(kHeaderBytes);
  h.u64(length);
  h.u64(sum);
  return std::move(h.bytes());
}

ReplicaState parse_payload(std::string_view bytes, uint32_t version) {
  Reader r(bytes);
  ReplicaState s;
  s.config_toml = r.str("config text", kMaxText);
  s.replica = r.u32("replica");
  s.replicas = r.u32("replicas");
  s.seed = r.u64("seed");
  s.data_sets = r.u32("data sets");
  const uint32_t phase = r.u32("phase");
  if (phase > 2) throw codec::DecodeError("phase: unknown value");
  s.phase = static_cast<ReplicaPhase>(phase);
  s.eq = get_eq(r, version);
  s.t_start = r.f64("start time");
  s.start = get_stats(r, version);
  s.time = r.f64("time");
  s.kick_step = r.u64("kick step");
  s.strength = r.f64("noise strength");
  s.stats = get_stats(r, version);
  s.pos = get_vecs(r, "positions");
  s.vel = get_vecs(r, "velocities");
  if (version >= 2) {
    s.engine_state = r.str("engine state", r.left());
    s.in_set = r.boolean("data set under way");
    s.set_start = get_stats(r, version);
  }
  s.sets.resize(r.count("data-set records", 8 * (version >= 3 ? kThermoFields : 7), kMaxSets));
  for (Thermo& t : s.sets) t = get_thermo(r, version);
  s.sampler.curves.resize(r.count("sampler curves", 8, 64));
  for (auto& curve : s.sampler.curves) {
    curve.resize(r.count("sampler rows", 8, kMaxSets));
    for (auto& row : curve) row = r.f64s("sampler values", kMaxSets);
  }
  s.sampler.pooled_counts = r.f64s("pooled counts", kMaxSets);
  s.sampler.pooled_total = r.f64("pooled total");
  s.failure = r.str("failure", kMaxText);
  s.exit_code = r.i32("exit code");
  s.wall_seconds = r.f64("wall seconds");
  s.sequence = r.u64("sequence");
  if (version >= 4) s.protocol_state = r.str("protocol state", r.left());
  if (r.left() != 0) throw codec::DecodeError("payload: bytes after the last field");
  if (s.replicas == 0 || s.replica >= s.replicas || s.pos.size() != s.vel.size() ||
      s.sets.size() > s.data_sets)
    throw codec::DecodeError("payload: inconsistent replica, particle or data-set counts");
  return s;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(fmt::format("checkpoint '{}' cannot be read", p.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string encode_checkpoint(const ReplicaState& s) {
  Writer w;
  w.reserve(kHeaderBytes + s.engine_state.size() + 24 * (s.pos.size() + s.vel.size()) +
            s.config_toml.size() + s.failure.size() + 8 * s.sampler.pooled_counts.size() +
            (size_t(1) << 16));
  w.bytes().append(kHeaderBytes, '\0');  // the header's place: the checkpoint is never copied
  put_payload(w, s, nullptr, true);
  std::string& out = w.bytes();
  const std::string_view body = std::string_view(out).substr(kHeaderBytes);
  out.replace(0, kHeaderBytes, header(body.size(), codec::fnv1a64(body)));
  return std::move(out);
}

ReplicaState decode_checkpoint(std::string_view bytes, const std::string& source) {
  auto corrupt = [&](const std::string& why) {
    return InputError(fmt::format("checkpoint {} is corrupt: {}", source, why));
  };
  if (bytes.size() < kHeaderBytes ||
      std::string_view(bytes.data(), 8) != std::string_view(kMagic, 8))
    throw corrupt("not a grangas checkpoint (bad magic or shorter than the header)");
  Reader h(bytes.substr(8));
  const uint32_t version = h.u32("version"), header = h.u32("header size");
  const uint64_t length = h.u64("length"), sum = h.u64("checksum");
  if (version < 1 || version > kCheckpointVersion)
    throw corrupt(
        fmt::format("format version {} (this grangas reads 1 to {})", version, kCheckpointVersion));
  if (header != kHeaderBytes) throw corrupt("unexpected header size");
  if (length != bytes.size() - kHeaderBytes)
    throw corrupt(fmt::format("payload of {} bytes, header says {} (truncated?)",
                              bytes.size() - kHeaderBytes, length));
  const std::string_view body = bytes.substr(kHeaderBytes);
  if (codec::fnv1a64(body) != sum) throw corrupt("checksum mismatch");
  try {
    return parse_payload(body, version);
  } catch (const codec::DecodeError& e) {
    throw corrupt(e.what());
  }
}

std::optional<LoadedCheckpoint> load_checkpoint(
    const fs::path& dir, const std::function<void(const ReplicaState&)>& check,
    bool previous_only) {
  LoadedCheckpoint out;
  std::string errors;
  for (const char* name : {kCheckpointFile, kCheckpointPrevFile}) {
    if (previous_only && name == kCheckpointFile) {
      out.newest_ok = false;
      continue;
    }
    const fs::path p = dir / name;
    std::error_code ec;
    if (!fs::exists(p, ec)) {
      if (name == kCheckpointFile) out.newest_ok = false;
      continue;
    }
    try {
      out.state = decode_checkpoint(read_file(p), "'" + p.string() + "'");
      try {
        if (check) check(out.state);
      } catch (const InputError& e) {
        throw InputError(fmt::format("checkpoint '{}' {}", p.string(), e.what()));
      }
      out.file = p;
      return out;
    } catch (const InputError& e) {
      if (name == kCheckpointFile) out.newest_ok = false;
      out.warnings.push_back(e.what());
      errors += (errors.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  if (!errors.empty())
    throw InputError(fmt::format("no intact checkpoint in '{}': {}", dir.string(), errors));
  return std::nullopt;
}

ReplicaState run_with_fallback(std::optional<LoadedCheckpoint> resume,
                               const std::function<std::optional<LoadedCheckpoint>()>& previous,
                               const ReplicaRunner& run,
                               const std::function<void(const std::string&)>& log) {
  const fs::path from = resume ? resume->file : fs::path();
  auto stuck = [](const fs::path& file, const StuckError& e) {
    return InputError(fmt::format("checkpoint '{}' leads to a state that makes no progress ({})",
                                  file.string(), e.what()));
  };
  try {
    return run(std::move(resume));
  } catch (const StuckError& e) {
    if (from.empty()) throw;
    if (from.filename() != kCheckpointFile) throw stuck(from, e);
    std::optional<LoadedCheckpoint> prev = previous();
    if (!prev) throw stuck(from, e);
    log(
        fmt::format("warning: checkpoint '{}' leads to a state that makes no progress ({}); "
                    "using the previous checkpoint",
                    from.string(), e.what()));
    prev->newest_ok = false;  // checkpoint.bin is damaged: never rotate it into .prev
    const fs::path second = prev->file;
    try {
      return run(std::move(prev));
    } catch (const StuckError& e2) {
      throw stuck(second, e2);
    }
  }
}

void CheckpointWriter::write(const ReplicaState& s, const Engine* eng, bool particles,
                             bool rotate) {
  const fs::path cur = dir_ / kCheckpointFile, prev = dir_ / kCheckpointPrevFile;
  std::error_code ec;
  // rename() is atomic: at every moment an intact newest or previous checkpoint exists.
  if (rotate && newest_ok_ && fs::exists(cur, ec)) fs::rename(cur, prev);
  // Streamed in 1 MiB chunks, hashed on the way; the header (length, checksum) is written in
  // its place last, before the file is synced and renamed, so a torn file is never visible.
  write_file_atomic_stream(cur, [&](AtomicFileOut& out) {
    out.write(std::string(kHeaderBytes, '\0'));
    codec::Fnv1a64 sum;
    Writer w(
        [&](std::string_view piece) {
          sum.add(piece);
          out.write(piece);
        },
        size_t(1) << 20);
    put_payload(w, s, eng, particles);
    w.flush();
    out.write_at(0, header(w.written(), sum.value()));
  });
  newest_ok_ = true;
}

}  // namespace grangas
