// engine/engine.cpp — construction, the event loop and the three kinds of event.
#include "engine/engine.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/errors.hpp"
#include "engine/kick_ahead.hpp"

namespace grangas {

Engine::Engine(const EngineParams& p, const std::vector<Vec3>& pos, const std::vector<Vec3>& vel,
               double start_time, uint64_t kick_step, const std::vector<uint8_t>& species)
    : p_(p),
      n_(uint32_t(pos.size())),
      e_(p.restitution),
      t_now_(start_time),
      kick_step_(kick_step) {
  if (pos.size() != vel.size() || n_ < 2)
    throw std::invalid_argument("Engine: need N >= 2 particles");
  setup();
  if (!species.empty()) {
    if (species.size() != n_ || !mix_)
      throw std::invalid_argument("Engine: one species per particle, of a given mixture");
    for (uint32_t k = 0; k < n_; ++k) {
      if (species[k] >= pt_.k) throw std::invalid_argument("Engine: species index out of range");
      species_[k] = species[k];
    }
  }
  const double l = p_.box_length;
  for (uint32_t k = 0; k < n_; ++k) {
    Particle& a = part_[k];
    a.r = pos[k];
    for (int d = 0; d < 3; ++d) a.r[d] -= l * std::floor(a.r[d] / l);  // into [0, L)
    for (int d = 0; d < 3; ++d)
      if (a.r[d] >= l) a.r[d] = 0;
    a.v = vel[k];
    a.t = start_time;
    a.next = CellGrid::kNone;
    id_[k] = k;
    a.cell = grid_.cell_of(a.r.x, a.r.y, a.r.z);
    index_of_id_[k] = k;
  }
  // The cell lists, so that a fresh engine is a complete synchronised state: save_state()
  // before the first advance_to() (the cooling driver checkpoints its t = 0 sample) must give
  // bytes Engine(p, state) accepts (it refused empty lists: "cell lists inconsistent").
  // advance_to() re-sorts and rebuilds them (canonicalize), so the trajectory is unchanged.
  for (uint32_t k = n_; k-- > 0;) grid_.insert(part_.data(), k, grid_.linear(part_[k].cell));
  if (forcing_) next_kick_ = double(kick_step_ + 1) * forcing_->interval();
  ke_ = kinetic_energy();
  collapse_t0_ = start_time;
}

Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;

void Engine::setup() {
  if ((p_.interrupt_every & (p_.interrupt_every - 1)) != 0 || p_.interrupt_every == 0)
    throw std::invalid_argument("Engine: interrupt_every must be a power of two");
  if ((p_.watch_events & (p_.watch_events - 1)) != 0 || p_.watch_events == 0)
    throw std::invalid_argument("Engine: watch_events must be a power of two");
  // The bounds the state reader holds them to (a skin of 1e6 sigma would be no list).
  if (!(p_.list_skin >= 0 && p_.list_skin < 1e6) ||
      !(p_.list_headroom >= 1 && p_.list_headroom < 1e6))
    throw std::invalid_argument(
        "Engine: list_skin must be in [0, 1e6) and list_headroom in [1, 1e6)");
  check_mixture(p_.mixture);
  mix_ = !p_.mixture.empty();
  if (mix_) pt_.build(p_.mixture, p_.restitution);
  species_.assign(mix_ ? n_ : 0, 0);
  // Cells at least the largest contact distance wide (sigma = 1 without species), so that
  // every partner of a particle is in its 27 cells.
  const double sigma_max = p_.mixture.max_diameter();
  const double l = p_.box_length;
  const double density = n_ / (l * l * l);
  // Cells hold ~cell_occupancy particles, but are never below sigma nor fewer than 3 a side.
  const bool batches = p_.forcing && 2 * uint64_t(p_.forcing->kicked) > n_;
  const double occupancy = p_.cell_occupancy > 0 ? p_.cell_occupancy : (batches ? 0.6 : 0.45);
  double width = std::cbrt(occupancy / density);
  // With near-pair lists the event loop does not scan cells: wider cells only cost the batch
  // more pairs, and give the lists room for the distance fast particles cover in an interval.
  if (batches && p_.list_skin > 0) width = std::max(width, sigma_max + p_.list_skin);
  grid_.init(l, std::max(sigma_max, std::min(width, l / 3)), n_);
  part_.resize(n_);
  id_.resize(n_);
  ev_.assign(n_, Event{EventTree::kNever, EventTree::kNever, 0, 0, 0, 0, 1});
  index_of_id_.resize(n_);
  init_offsets();
  tree_.resize(n_ + 1);  // leaf n_ is the system event (kicks)
  if (p_.forcing) forcing_.emplace(*p_.forcing, n_);
  // TC memory: absolute times, kept across advance_to() calls (the engine state carries it).
  last_collision_.assign(p_.tc_time > 0 ? n_ : 0, -EventTree::kNever);
  segment_limit_ = p_.reorder_collisions > 0 ? p_.reorder_collisions : ~uint64_t(0);
  pool_ = std::make_unique<WorkerPool>(p_.threads);
  if (forcing_ && forcing_->global() && pool_->size() > 1)
    ahead_ = std::make_unique<KickAhead>(*forcing_);
  select_kernels();
}

void Engine::set_noise_strength(double f) {
  if (forcing_) forcing_->set_strength(f);
}

bool Engine::advance_to(double t, const Interrupt& interrupt) {
  if (in_segment_ && t != target_)
    throw std::invalid_argument("Engine::advance_to: an interrupted call must be continued");
  if (!in_segment_ && t < t_now_)
    throw std::invalid_argument("Engine::advance_to: time runs forward only");
  target_ = t;
  // Every segment starts from a synchronised state and rebuilds from it alone, so that a run
  // resumed from a checkpoint taken between calls follows the same trajectory bit for bit.
  const double every = p_.reorder_interval;
  // A segment that ended on its collision count is continued by the next one without a new
  // collapse window or watchdog look: a collapse (many collisions, no time) would otherwise end
  // segments every reorder_collisions and never reach the detector's 2^20 collisions.
  bool counted_end = false;
  for (;;) {
    if (!in_segment_) {
      double next = every > 0 ? (std::floor(t_now_ / every) + 1) * every : t;
      while (every > 0 && next <= t_now_) next += every;  // t_now_ / every rounded down a step
      stop_ = std::min(next, t);
      segment_t0_ = t_now_;
      canonicalize(!counted_end);
      rebuild();
      in_segment_ = true;
    }
    if (!(mix_ ? run_events<true>(interrupt) : run_events<false>(interrupt))) return false;
    counted_end = segment_collisions_ == segment_limit_;
    sync_all(stop_);
    in_segment_ = false;
    segment_collisions_ = 0;
    if (stop_ >= t) return true;
  }
}

// The synchronised state in the form a fresh Engine built from snapshot() would have:
// positions wrapped into [0, L) as snapshot() does, cells recomputed from positions, arrays
// sorted by (cell, id), the running energy summed in that order, the collapse window reset
// (unless `new_window` is false: the segment continues one that ended on its collision count).
void Engine::canonicalize(bool new_window) {
  for (Particle& a : part_) a.cell = wrapped_cell(a);  // reorder() rebuilds the cell lists
  reorder();
  ke_ = kinetic_energy();
  if (!new_window) return;
  // A new segment: time has moved since the watchdog's last look (a judged window, unless
  // the engine was just loaded).
  if (watch_t0_ != -EventTree::kNever && t_now_ - watch_t0_ > progress_least()) ++progress_looks_;
  events_ = 0;
  collisions_in_window_ = 0;
  collapse_t0_ = t_now_;
  watch_t0_ = t_now_;
}

template <bool kMix>
bool Engine::run_events(const Interrupt& interrupt) {
  const uint64_t mask = p_.interrupt_every - 1;
  for (;;) {
    const double t = tree_.top_time();
    if (!(t < stop_)) return true;
    const uint32_t i = tree_.top();
    tree_.prefetch(i);  // i is re-scheduled at the end of its event
    // The partner's lines with i's: the calendar names it, so they need not wait for ev_[i].
    if (const uint32_t j = tree_.top_aux(); j < n_) {
      __builtin_prefetch(&part_[i]);
      __builtin_prefetch(&part_[j]);
      __builtin_prefetch(&ev_[j]);
      tree_.prefetch(j);
    }
    stats_.ke_integral += ke_ * (t - t_now_);
    t_now_ = t;
    if (i == n_) {
      system_event(t);
    } else {
      Event& e = ev_[i];
      if (e.t_coll <= e.t_cross) {
        const uint32_t j = e.partner;
        if (ev_[j].stamp == e.partner_stamp) {
          collide<kMix>(i, j, t);
          if (++segment_collisions_ == segment_limit_) {  // the segment ends here (engine.hpp)
            stop_ = t;
            return true;
          }
        } else {  // the partner changed course since: predict again (lazy invalidation)
          ++stats_.stale_events;
          if (listed_)
            predict_list<kMix>(i, CellGrid::kNone);
          else
            predict_cells<kMix>(i, 0, 0, CellGrid::kNone);
          schedule(i);
        }
      } else {
        cross<kMix>(i, t);
      }
    }
    // Checked after the event, so that a continued call starts with the next one. The
    // watchdog rides on the same rare branch: the hot loop pays nothing for it.
    if ((++events_ & mask) == 0 || i == n_) {
      if ((events_ & (p_.watch_events - 1)) == 0) check_progress();
      if (interrupt && interrupt()) return false;
    }
  }
}

template <bool kMix>
void Engine::collide(uint32_t i, uint32_t j, double t) {
  Particle& a = part_[i];
  Particle& b = part_[j];
  advance(a, t);
  advance(b, t);
  const double l = p_.box_length, half = 0.5 * l;
  Vec3 dr = b.r - a.r;
  for (int k = 0; k < 3; ++k) dr[k] -= dr[k] > half ? l : (dr[k] < -half ? -l : 0.0);
  const Vec3 n = (1.0 / norm(dr)) * dr;
  const double gn = dot(a.v - b.v, n);  // normal approach speed
  // The species path: the pair's table row (read here only, never in a free flight).
  [[maybe_unused]] const uint32_t pair = kMix ? species_[i] * pt_.k + species_[j] : 0;
  double e = kMix ? pt_.e[pair] : e_;
  if (gn < p_.guard_speed) {  // collapse guard: a vanishing normal speed collides elastically
    e = 1.0;
    ++stats_.guarded_collisions;
  } else if (p_.tc_time > 0) {  // TC model: no dissipation within t_c of a previous contact
    double& la = last_collision_[id_[i]];
    double& lb = last_collision_[id_[j]];
    if (t - la < p_.tc_time || t - lb < p_.tc_time) {
      e = 1.0;
      ++stats_.tc_elastic;
    }
  }
  if (p_.tc_time > 0) last_collision_[id_[i]] = last_collision_[id_[j]] = t;
  int bin = kSpeedBins - 1;  // decades of g_n, scanned from the top (most collisions are near 1)
  for (double edge = 10.0 * p_.speed_unit; bin > 0 && !(gn >= edge); edge *= 0.1) --bin;
  ++stats_.approach_speed[size_t(bin)];
  if (gn > 0) {
    if constexpr (kMix) {
      // The momentum-conserving rule of the reduced mass mu = m_a m_b / (m_a + m_b): normal
      // impulse J = (1 + e) mu g_n, energy loss (1 - e^2) mu g_n^2 / 2. With m = 1 every
      // product below equals the monodisperse one bit for bit (mu = 1/2 and x / 1 = x).
      const double ma = pt_.mass[species_[i]], mb = pt_.mass[species_[j]];
      const double mu = ma * mb / (ma + mb);
      const double jn = (1.0 + e) * mu * gn;  // impulse on b
      a.v -= (jn / ma) * n;
      b.v += (jn / mb) * n;
      const double loss = 0.5 * mu * (1.0 - e * e) * gn * gn;
      ke_ -= loss;
      stats_.dissipated_energy += loss;
      stats_.virial += pt_.sigma[pair] * jn;
    } else {
      const double jn = 0.5 * (1.0 + e) * gn;  // impulse on b (reduced mass 1/2)
      a.v -= jn * n;
      b.v += jn * n;
      const double loss = 0.25 * (1.0 - e * e) * gn * gn;  // (1-e^2) g_n^2 / 4
      ke_ -= loss;
      stats_.dissipated_energy += loss;
      stats_.virial += jn;  // sigma * J with sigma = 1
    }
  }
  ++stats_.collisions;
  ++ev_[i].stamp;
  ++ev_[j].stamp;
  if (log_) log_->push_back({t, id_[i], id_[j], gn});
  // They separate after the collision, so neither can hit the other again until one of
  // them changes course: skip the pair (this also keeps e = 0 pairs from re-colliding).
  if (listed_ && (norm2(a.v) > list_vb2_ || norm2(b.v) > list_vb2_)) {
    relist<kMix>(t, i, j);  // the lists hold while no speed exceeds their bound: re-make them now
  } else {
    predict_apart<kMix>(i, j);
    predict_apart<kMix>(j, i);
  }
  // Only collisions count towards the collapse detector: kicks and crossings at a high rate
  // are no collapse (a tiny forcing.kick_interval made 2^20 kick events look like one).
  if ((++collisions_in_window_ & 0xFFFFFu) == 0) check_collapse();
}

// Particle p's next event after its collision with q, which it cannot hit again before one
// of them changes course (on lists or on cells, as the interval runs).
template <bool kMix>
void Engine::predict_apart(uint32_t p, uint32_t q) {
  if (listed_) {
    predict_list<kMix>(p, q);
  } else {
    predict_cells<kMix>(p, 0, 0, q);
    predict_crossing(p);
  }
  schedule(p);
}

template <bool kMix>
void Engine::cross(uint32_t i, double) {
  Particle& a = part_[i];
  const Event& e = ev_[i];
  const int k = e.cross_axis, d = e.cross_dir;
  const int m = int(grid_.per_side());
  const uint32_t old_cell = a.cell;
  int c[3] = {int(CellGrid::coord(old_cell, 0)), int(CellGrid::coord(old_cell, 1)),
              int(CellGrid::coord(old_cell, 2))};
  c[k] += d;
  // Periodic wrap: shift the stored position by L; the trajectory is unchanged.
  if (c[k] == m) {
    c[k] = 0;
    a.r[k] -= p_.box_length;
  } else if (c[k] < 0) {
    c[k] = m - 1;
    a.r[k] += p_.box_length;
  }
  a.cell = CellGrid::pack(uint32_t(c[0]), uint32_t(c[1]), uint32_t(c[2]));
  grid_.remove(part_.data(), i, grid_.linear(old_cell));
  grid_.insert(part_.data(), i, grid_.linear(a.cell));
  ++stats_.cell_crossings;
  predict_cells<kMix>(i, k, d, CellGrid::kNone);
  predict_crossing(i);
  schedule(i);
}

template bool Engine::run_events<false>(const Interrupt&);
template bool Engine::run_events<true>(const Interrupt&);
template void Engine::predict_apart<false>(uint32_t, uint32_t);
template void Engine::predict_apart<true>(uint32_t, uint32_t);

void Engine::system_event(double t) {
  const uint64_t step = kick_step_++;
  next_kick_ = double(kick_step_ + 1) * forcing_->interval();
  ++stats_.kick_events;
  if (forcing_->global())
    global_kick(t, step);
  else
    few_kicks(t, step);
  tree_.update(n_, calendar_leaves());
}

void Engine::check_collapse() {
  if (t_now_ - collapse_t0_ < p_.collapse_window)
    throw CollapseError(fmt::format(
        "inelastic collapse at t = {:.6g}: 1048576 collisions advanced time by only {:.3g} "
        "(< {:.3g}) although collisions slower than the guard speed {:.3g} are made elastic; "
        "raise engine.collapse_guard or the restitution",
        t_now_, t_now_ - collapse_t0_, p_.collapse_window, p_.guard_speed));
  collapse_t0_ = t_now_;
}

// Every watch_events (2^24) events time must move by more than the collapse window (or, without
// one, by more than 64 ulps of t). No sound state comes near: the slowest is a few kicks per event
// at the shortest kick interval, 2^24 events >= 2^24 * 2e-4 tau / (3 N) = 1100 tau / N against
// a window of 1e-6 * 2^20 tau / (5 N) = 0.2 tau / N (run/plan.cpp), and a collapse is caught
// 16 times earlier by check_collapse(). A damaged state that loops in place is caught here.
double Engine::progress_least() const {
  return std::max(p_.collapse_window,
                  64 * std::numeric_limits<double>::epsilon() * std::abs(t_now_));
}

void Engine::check_progress() {
  const double moved = t_now_ - watch_t0_;
  const double least = progress_least();
  if (!(moved > least))
    throw StuckError(fmt::format(
        "the event loop made no progress: {} events advanced time by {:.3g} (at least {:.3g} "
        "expected) at t = {:.17g}; the state is damaged",
        p_.watch_events, moved, least, t_now_));
  if (watch_t0_ != -EventTree::kNever) ++progress_looks_;
  watch_t0_ = t_now_;
}

double Engine::kinetic_energy() const {
  double s = 0;
  if (mix_) {
    for (uint32_t k = 0; k < n_; ++k) s += pt_.mass[species_[k]] * norm2(part_[k].v);
  } else {
    for (const Particle& a : part_) s += norm2(a.v);
  }
  return 0.5 * s;
}

Vec3 Engine::momentum() const {
  Vec3 s{0, 0, 0};
  for (uint32_t k = 0; k < n_; ++k) s += (mix_ ? pt_.mass[species_[k]] : 1.0) * part_[k].v;
  return s;
}

// A particle's position at time(), wrapped into [0, L): one drift for snapshot() and the
// checkpoint's particle_by_id(), so the two can never disagree.
Vec3 Engine::position_now(const Particle& a) const {
  const double l = p_.box_length;
  Vec3 r = a.r + (t_now_ - a.t) * a.v;
  for (int d = 0; d < 3; ++d) {
    if (r[d] < 0) r[d] += l;
    if (r[d] >= l) r[d] -= l;
  }
  return r;
}

Snapshot Engine::snapshot() const {
  Snapshot s;
  s.time = t_now_;
  s.box_length = p_.box_length;
  s.id.resize(n_);
  s.pos.resize(n_);
  s.vel.resize(n_);
  for (uint32_t k = 0; k < n_; ++k) {
    s.id[k] = id_[k];
    s.pos[k] = position_now(part_[k]);
    s.vel[k] = part_[k].v;
  }
  if (mix_) {  // the species travel with the particles to the samplers and the files
    s.species.assign(species_.begin(), species_.begin() + n_);
    for (const SpeciesParams& sp : p_.mixture.species) {
      s.species_name.push_back(sp.name);
      s.species_diameter.push_back(sp.diameter);
      s.species_mass.push_back(sp.mass);
    }
  }
  return s;
}

void Engine::particle_by_id(uint32_t id, Vec3& pos, Vec3& vel) const {
  const Particle& a = part_[index_of_id_[id]];
  pos = position_now(a);
  vel = a.v;
}

void Engine::state_by_id(std::vector<Vec3>& pos, std::vector<Vec3>& vel) const {
  pos.resize(n_);
  vel.resize(n_);
  for (uint32_t id = 0; id < n_; ++id) particle_by_id(id, pos[id], vel[id]);
}

double Engine::min_pair_distance_all_pairs() const {
  const double l = p_.box_length, half = 0.5 * l;
  double best = 1e300;
  for (uint32_t i = 0; i < n_; ++i) {
    const Vec3 ri = part_[i].r + (t_now_ - part_[i].t) * part_[i].v;
    for (uint32_t j = i + 1; j < n_; ++j) {
      Vec3 dr = part_[j].r + (t_now_ - part_[j].t) * part_[j].v - ri;
      for (int k = 0; k < 3; ++k) {
        dr[k] -= l * std::floor(dr[k] / l);
        if (dr[k] > half) dr[k] -= l;
      }
      best =
          std::min(best, norm2(dr) / (mix_ ? pt_.sigma2[species_[i] * pt_.k + species_[j]] : 1.0));
    }
  }
  return std::sqrt(best);
}

void Engine::release_scratch() {
  std::vector<uint32_t>().swap(kick_slots_);
  std::vector<uint32_t>().swap(kick_ids_);
  std::vector<Vec3>().swap(kick_xi_);
  std::vector<uint32_t>().swap(cell_start_);
  std::vector<std::vector<uint32_t>>().swap(chunk_order_);
  batch_.release();
  if (listed_)
    near_.release_found();  // the lists themselves are state until the next kick
  else
    near_.release();
  if (forcing_) forcing_->release_scratch();
  if (ahead_) {
    try {
      ahead_->task.wait();
    } catch (...) {  // the job's error is dropped with its buffers: they are only scratch
    }
    ahead_->step = ~uint64_t(0);
    std::vector<uint32_t>().swap(ahead_->slots);
    std::vector<Vec3>().swap(ahead_->xi);
    ahead_->noise.release_scratch();
  }
}

size_t Engine::bytes() const {
  size_t ahead_bytes = 0;
  if (ahead_) {
    ahead_->task.wait_idle();  // its buffers are the job's until then
    ahead_bytes =
        ahead_->slots.capacity() * 4 + ahead_->xi.capacity() * sizeof(Vec3) + ahead_->noise.bytes();
  }
  size_t chunk_bytes = 0;
  for (const auto& c : chunk_order_) chunk_bytes += c.capacity() * 4;
  return part_.capacity() * sizeof(Particle) + id_.capacity() * 4 + species_.capacity() +
         ev_.capacity() * sizeof(Event) + index_of_id_.capacity() * 4 + grid_.bytes() +
         tree_.bytes() +
         (kick_slots_.capacity() + kick_ids_.capacity() + cell_start_.capacity()) * 4 +
         kick_xi_.capacity() * sizeof(Vec3) + (forcing_ ? forcing_->bytes() : 0) + chunk_bytes +
         batch_.bytes() + near_.bytes() + ahead_bytes;
}

}  // namespace grangas
