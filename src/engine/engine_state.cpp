// engine/engine_state.cpp — the engine's whole state as bytes, and an engine rebuilt from them.
//
// Mid-interval checkpoints (a stop or a checkpoint at any wall-clock moment) must not
// synchronise the particles: that would change the trajectory at a wall-clock-chosen instant.
// So everything the event loop reads is saved as it is: particles with their own times,
// pending events with stamps, ids, cell lists, kick state, counters. What follows from
// those is rebuilt: the calendar (leaf i is the earlier of particle i's two event times, leaf N
// the next kick; inner nodes are a function of the leaves) and the horizon. Scratch arrays are
// not state. Decoding checks every index, link and time against the invariants of the event
// loop, so that damaged bytes give an error, never a crash or a loop that makes no progress.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/byte_codec.hpp"
#include "engine/engine.hpp"
#include "engine/kick_ahead.hpp"  // complete for the constructor's unwinding

namespace grangas {

namespace {

constexpr uint32_t kMagic = 0x474E4553;  // "SENG"
// Version 2 adds the TC counter, the approach-speed histogram and the TC model's memory.
// Version 3 adds the near-pair lists of an interval run on them (and their wider cells).
// Version 4 adds the species: K, each species' diameter and mass, each particle's species
// (K = 0: monodisperse, no per-particle field) and the lists' reach beyond contact.
// Version 5 adds, last, the segment's collision count (EngineParams::reorder_collisions); a
// state of an older version counts its segment's collisions from the resume.
constexpr uint32_t kVersion = 5;

template <class W>
void put_stats(W& w, const EngineStats& s) {
  for (uint64_t v : {s.collisions, s.guarded_collisions, s.cell_crossings, s.stale_events, s.kicks,
                     s.kick_events, s.rebuilds, s.tc_elastic})
    w.u64(v);
  for (uint64_t v : s.approach_speed) w.u64(v);
  for (double v : {s.injected_energy, s.dissipated_energy, s.virial, s.ke_integral}) w.f64(v);
}

EngineStats get_stats(codec::Reader& r, uint32_t version) {
  EngineStats s;
  for (uint64_t* v : {&s.collisions, &s.guarded_collisions, &s.cell_crossings, &s.stale_events,
                      &s.kicks, &s.kick_events, &s.rebuilds})
    *v = r.u64("engine counters");
  if (version >= 2) {
    s.tc_elastic = r.u64("engine counters");
    for (uint64_t& v : s.approach_speed) v = r.u64("engine counters");
  }
  for (double* v : {&s.injected_energy, &s.dissipated_energy, &s.virial, &s.ke_integral})
    *v = r.f64("engine counters");
  return s;
}

[[noreturn]] void bad(const std::string& why) {
  throw std::invalid_argument("engine state: " + why);
}

}  // namespace

// The layout is written once, in write_state(); state_bytes() runs it through a codec::Counter
// (O(N) additions, no bytes), so the checkpoint's length prefix is the size by construction.
uint64_t Engine::state_bytes() const {
  codec::Counter c;
  write_state(c);
  return c.written();
}

std::string Engine::save_state() const {
  codec::Writer w;
  w.reserve(state_bytes());  // exactly, so that the string is never copied while it grows
  save_state(w);
  return std::move(w.bytes());
}

void Engine::save_state(codec::Writer& w) const {
  write_state(w);
}

template <class W>
void Engine::write_state(W& w) const {
  const uint32_t cells = grid_.per_side() * grid_.per_side() * grid_.per_side();
  w.u32(kMagic);
  w.u32(kVersion);
  w.u32(n_);
  w.u32(grid_.per_side());
  w.f64(p_.list_skin);  // v3: the lists' parameters (the skin sets the cells), as run
  w.f64(p_.list_headroom);
  w.u32(p_.mixture.size());  // v4: the species (the pair restitutions are parameters)
  for (const SpeciesParams& sp : p_.mixture.species) {
    w.f64(sp.diameter);
    w.f64(sp.mass);
  }
  for (double v :
       {t_now_, ke_, next_kick_, stop_, target_, segment_t0_, collapse_t0_, noise_strength()})
    w.f64(v);
  for (uint64_t v : {kick_step_, events_, collisions_in_window_}) w.u64(v);
  w.u32(rebuilds_since_reorder_);
  w.boolean(in_segment_);
  w.boolean(listed_);
  put_stats(w, stats_);
  w.f64s(last_collision_);
  for (uint32_t k = 0; k < n_; ++k) {
    const Particle& a = part_[k];
    for (int d = 0; d < 3; ++d) w.f64(a.r[d]);
    for (int d = 0; d < 3; ++d) w.f64(a.v[d]);
    w.f64(a.t);
    w.u32(a.cell);
    w.u32(a.next);
    w.u32(id_[k]);
    if (mix_) w.u32(species_[k]);
    const Event& e = ev_[k];
    w.f64(e.t_coll);
    w.f64(e.t_cross);
    w.u32(e.partner);
    w.u32(e.partner_stamp);
    w.u32(e.stamp);
    w.u32(e.cross_axis);
    w.i32(e.cross_dir);
  }
  for (uint32_t c = 0; c < cells; ++c) w.u32(grid_.head(c));
  if (listed_) {
    w.f64(list_vb2_);
    w.f64(list_gap_);
    w.f64(list_pad_);
    for (uint32_t v : near_.offsets()) w.u32(v);
    for (uint32_t v : near_.entries()) w.u32(v);
  }
  w.u64(segment_collisions_);  // v5
}

Engine::Engine(const EngineParams& p, std::string_view state) : p_(p), e_(p.restitution) {
  codec::Reader r(state);
  try {
    if (r.u32("magic") != kMagic) bad("not an engine state");
    const uint32_t version = r.u32("version");
    if (version < 1 || version > kVersion) bad("not an engine state");
    n_ = r.u32("particle count");
    // Bound N by the bytes present before allocating anything (each particle is > 100 bytes).
    if (n_ < 2 || n_ > r.left() / 100) bad("particle count out of range");
    const uint32_t m = r.u32("cells per side");
    if (version >= 3) {  // the state's own: a state resumed from version 2 keeps its cells
      p_.list_skin = r.f64("near-pair list parameters");
      p_.list_headroom = r.f64("near-pair list parameters");
      if (!(p_.list_skin >= 0 && p_.list_skin < 1e6 && p_.list_headroom >= 1 &&
            p_.list_headroom < 1e6))
        bad("near-pair list parameters out of range");
    } else {
      p_.list_skin = 0;  // its cells were those of no lists
    }
    // The species are the particles' own (a state before them is monodisperse): the
    // parameters must name the same ones, bit for bit, since they set the cells and contacts.
    const uint32_t species = version >= 4 ? r.u32("species count") : 0;
    if (species != p_.mixture.size()) bad("species of other parameters");
    for (uint32_t s = 0; s < species; ++s) {
      const double d = r.f64("species"), m = r.f64("species");
      if (d != p_.mixture.species[s].diameter || m != p_.mixture.species[s].mass)
        bad("species of other parameters");
    }
    setup();
    if (m != grid_.per_side()) bad("cell grid of other parameters");
    for (double* v : {&t_now_, &ke_, &next_kick_, &stop_, &target_, &segment_t0_, &collapse_t0_})
      *v = r.f64("times");
    const double strength = r.f64("noise strength");
    for (uint64_t* v : {&kick_step_, &events_, &collisions_in_window_}) *v = r.u64("counters");
    rebuilds_since_reorder_ = r.u32("counters");
    in_segment_ = r.boolean("segment flag");
    if (version >= 3) listed_ = r.boolean("list flag");
    if (listed_ && !in_segment_) bad("near-pair lists outside a segment");
    stats_ = get_stats(r, version);
    if (version >= 2) last_collision_ = r.f64s("TC memory", n_);
    if (p_.tc_time > 0 && last_collision_.size() != n_)
      last_collision_.assign(n_, -EventTree::kNever);
    if (!std::isfinite(t_now_) || !std::isfinite(ke_) || !std::isfinite(strength) || strength < 0)
      bad("times or energies not finite");
    if (forcing_ && next_kick_ != double(kick_step_ + 1) * forcing_->interval())
      bad("next kick time does not match the kick step");
    // Inside a segment: segment start <= now <= stop <= target, all finite.
    if (in_segment_ && !(std::isfinite(segment_t0_) && segment_t0_ <= t_now_ && t_now_ <= stop_ &&
                         stop_ <= target_ && std::isfinite(target_)))
      bad("segment times out of order");
    // The collapse window opened at or before now (canonicalize() opens it at a segment's start,
    // or keeps it open across segments that ended on their collision count).
    if (in_segment_ && !(collapse_t0_ <= t_now_ && collapse_t0_ >= 0))
      bad("collapse window out of range");
    for (double tc : last_collision_)
      if (!(tc <= t_now_ || tc == -EventTree::kNever)) bad("TC memory out of range");
    // Pending events lie between now and the horizon (predictions beyond it are kNever):
    // the calendar's minimum is now, and nothing is predicted into the past.
    const double horizon = forcing_ && forcing_->global() ? std::min(stop_, next_kick_) : stop_;
    auto pending = [&](double x) {
      return x == EventTree::kNever || (x >= t_now_ && x <= horizon);
    };
    const double w = grid_.width(), slop = 1e-6 * w;
    std::vector<uint8_t> seen(n_, 0);
    for (uint32_t k = 0; k < n_; ++k) {
      Particle& a = part_[k];
      for (int d = 0; d < 3; ++d) a.r[d] = r.f64("particles");
      for (int d = 0; d < 3; ++d) a.v[d] = r.f64("particles");
      a.t = r.f64("particles");
      a.cell = r.u32("particles");
      a.next = r.u32("particles");
      const uint32_t id = r.u32("particles");
      if (mix_) {
        const uint32_t s = r.u32("particles");
        if (s >= pt_.k) bad("species out of range");
        species_[k] = uint8_t(s);
      }
      Event& e = ev_[k];
      e.t_coll = r.f64("events");
      e.t_cross = r.f64("events");
      e.partner = r.u32("events");
      e.partner_stamp = r.u32("events");
      e.stamp = r.u32("events");
      const uint32_t axis = r.u32("events");
      const int32_t dir = r.i32("events");
      if (id >= n_ || seen[id]) bad("ids are not a permutation");
      seen[id] = 1;
      id_[k] = id;
      index_of_id_[id] = k;
      for (int d = 0; d < 3; ++d)
        if (!std::isfinite(a.r[d]) || !std::isfinite(a.v[d])) bad("particle not finite");
      // No particle holds more than the total kinetic energy (up to the running sum's
      // round-off): a damaged speed of 1e100 would make crossings that never advance time.
      const double mass = mix_ ? pt_.mass[species_[k]] : 1.0;
      if (!(0.5 * mass * norm2(a.v) <= ke_ * (1 + 1e-6) + 1e-300))
        bad("speed above the total energy");
      // Between segments every particle is at time(); inside one, at its last event.
      const bool t_ok = in_segment_ ? segment_t0_ <= a.t && a.t <= t_now_ : a.t == t_now_;
      if (!t_ok || e.partner >= n_ || axis > 2 || (dir != 1 && dir != -1) || std::isnan(e.t_coll) ||
          std::isnan(e.t_cross) || a.cell >> 30 || (listed_ && e.t_cross != EventTree::kNever) ||
          (in_segment_ && !(pending(e.t_coll) && pending(e.t_cross))))
        bad("particle or event out of range");
      // Every crossing before now has been processed, so brought to now a particle is
      // inside its cell (up to round-off): else its crossings would never bring it home.
      // On near-pair lists there are no crossings: it is within delta / 2 < w of its cell.
      const double reach = listed_ ? w : 0.0;
      for (int d = 0; d < 3; ++d) {
        const double lo = CellGrid::coord(a.cell, d) * w, x = a.r[d] + (t_now_ - a.t) * a.v[d];
        if (!(x >= lo - reach - slop && x <= lo + w + reach + slop))
          bad("particle outside its cell");
      }
      e.cross_axis = uint8_t(axis);
      e.cross_dir = int8_t(dir);
    }
    // The running total is the particles' energy up to its round-off (it is re-summed at
    // every segment start and kick): a damaged total would let a damaged speed pass above.
    const double ke = kinetic_energy();
    if (!(std::abs(ke_ - ke) <= 1e-6 * ke + 1e-300)) bad("kinetic energy is not the particles'");
    const uint32_t cells = m * m * m;
    if (r.left() / 4 < cells) bad("truncated cell lists");
    std::vector<uint32_t> heads(cells);
    for (uint32_t& h : heads) h = r.u32("cell lists");
    if (!grid_.restore(heads, part_.data(), n_)) bad("cell lists inconsistent");
    if (listed_) read_lists(r, version);
    if (version >= 5) segment_collisions_ = r.u64("segment collisions");
    if (segment_collisions_ >= segment_limit_ || (!in_segment_ && segment_collisions_ != 0))
      bad("segment collisions out of range");
    if (r.left() != 0) bad("bytes after the end");
    if (forcing_) forcing_->set_strength(strength);
    // Not state: the first look after a resume passes (a state saved a few events before a
    // look would otherwise be judged on those few events), later looks as in the run.
    watch_t0_ = -EventTree::kNever;
    if (in_segment_) {   // as rebuild() and schedule() leave them
      horizon_ = horizon;
      build_calendar();
    }
  } catch (const codec::DecodeError& e) {
    bad(e.what());
  }
}

// The near-pair lists: rows that start at 0, never shrink and end at the entry count;
// partners that are particles and not the row's own; the bound and reach finite, >= 0.
void Engine::read_lists(codec::Reader& r, uint32_t version) {
  list_vb2_ = r.f64("near-pair lists");
  list_gap_ = r.f64("near-pair lists");
  list_pad_ = version >= 4 ? r.f64("near-pair lists") : std::sqrt(list_gap_ + 1.0) - 1.0;
  if (!(list_vb2_ >= 0 && list_vb2_ < EventTree::kNever && list_gap_ >= 0 &&
        list_gap_ < EventTree::kNever && list_pad_ >= 0 && list_pad_ < EventTree::kNever))
    bad("near-pair list bound out of range");
  if (r.left() / 4 < size_t(n_) + 1) bad("truncated near-pair lists");
  std::vector<uint32_t> offsets(size_t(n_) + 1), entries;
  for (uint32_t& v : offsets) v = r.u32("near-pair lists");
  // A listed state never holds a speed above the bound: the collision that made one re-made
  // the lists at once. (A damaged speed would fly unchecked through the lists' interval.)
  for (uint32_t k = 0; k < n_; ++k)
    if (!(norm2(part_[k].v) <= list_vb2_)) bad("speed above the near-pair lists' bound");
  if (offsets[0] != 0) bad("near-pair lists inconsistent");
  for (uint32_t k = 0; k < n_; ++k)
    if (offsets[k + 1] < offsets[k]) bad("near-pair lists inconsistent");
  if (r.left() / 4 < offsets[n_]) bad("truncated near-pair lists");
  entries.resize(offsets[n_]);
  for (uint32_t& v : entries) v = r.u32("near-pair lists");
  for (uint32_t k = 0; k < n_; ++k)
    for (uint32_t q = offsets[k]; q < offsets[k + 1]; ++q)
      if (entries[q] >= n_ || entries[q] == k) bad("near-pair lists inconsistent");
  near_.assign(std::move(offsets), std::move(entries));
}

}  // namespace grangas
