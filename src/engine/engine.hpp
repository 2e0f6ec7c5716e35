// engine/engine.hpp — event-driven MD of smooth inelastic hard spheres in a periodic cube.
//
// What it offers: Engine, which advances N spheres (sigma = 1, m = 1, restitution e, no
// rotation; or a mixture of species with their own sigma_s, m_s and e_st, engine/species.hpp)
// with pair collisions, cell crossings and white-noise kicks (forcing/) in one
// calendar, and hands out the state as a Snapshot. It knows nothing of analysis or files.
//
// Design, as in the fastest event-driven codes: cell lists; one pending event per particle
// with stamps that invalidate stale partners lazily; delayed particle states; a tournament
// tree calendar; arrays reordered in space; and a prediction horizon: when every particle is
// re-predicted at the next global kick or stop anyway, events beyond it are never computed.
// Between global kicks the event loop runs on near-pair lists made by the batch when the
// fastest particle cannot carry a pair across their skin before the next kick
// (engine/near_list.hpp): no cell scans and no crossings.
// Between completed advance_to() calls the state is synchronised: all particles at time().
// advance_to() can also be interrupted (a predicate checked every few thousand events) and
// leaves the state untouched; save_state() serialises the whole unsynchronised state, and an
// Engine built from those bytes continues bit for bit (engine_state.cpp).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/snapshot.hpp"
#include "core/vec3.hpp"
#include "core/worker_pool.hpp"
#include "engine/batch_copy.hpp"
#include "engine/cell_grid.hpp"
#include "engine/event_tree.hpp"
#include "engine/huge_alloc.hpp"
#include "engine/near_list.hpp"
#include "engine/particle.hpp"
#include "engine/species.hpp"
#include "forcing/white_noise.hpp"

namespace grangas {

namespace codec {
class Writer;
class Reader;
}  // namespace codec

struct EngineParams {
  double box_length = 0;
  double restitution = 1;
  double guard_speed = 0;  // normal approach speeds below this collide elastically
  // TC model (Luding & McNamara, Granular Matter 1, 113 (1998)): a collision is elastic when
  // either sphere collided less than tc_time ago (0 = off); docs/collapse.md.
  double tc_time = 0;
  // Unit of the approach-speed histogram (EngineStats::approach_speed), sqrt(T) of the run.
  double speed_unit = 1;
  double collapse_window = 0;  // collapse if 2^20 collisions advance time less than this
  // Wanted mean particles per cell (cells never below sigma); 0 = auto. Measured best at
  // nu = 21.4 %, N = 477,500 (docs/performance.md): 0.6 when global kicks re-predict everyone
  // every 0.1 collision times (fewer cells, cheaper batches), 0.45 otherwise (fewer pair checks).
  // With global kicks the cells are also at least 1 + list_skin wide (0.9 per cell at 21.4 %).
  double cell_occupancy = 0;
  // Near-pair lists with global kicks (engine/near_list.hpp): cells are made at least
  // 1 + list_skin wide, and an interval whose fastest particle times list_headroom crosses
  // at most that skin before the next kick is run on the lists (no cell crossings); a
  // collision that makes a particle faster than that bound re-makes the lists at once.
  // list_skin = 0: cells and crossings always. Results do not depend on the thread count.
  double list_skin = 0.3;
  double list_headroom = 1.1;
  uint32_t reorder_every = 16;  // rebuilds between spatial reorderings of the arrays
  // Without global kicks the arrays lose their spatial order as particles diffuse, so a
  // segment (re-synchronise, re-sort, re-predict: O(N)) also ends after this many collisions
  // of its own (0 = only at advance_to's targets). Counted in collisions, so its cost per
  // collision stays the same however the temperature changes (free cooling); the count is
  // part of the state, so a resumed run re-sorts after the same collisions.
  uint64_t reorder_collisions = 0;
  // With forcing (kicks at fixed times that hold T steady): a segment also ends at every
  // multiple of this time (0 = off), the same moments for a resumed run.
  double reorder_interval = 0;
  // Events between two calls of advance_to()'s interrupt predicate (a power of two; it is
  // also called after every kick event, whose cost grows with N_k).
  uint32_t interrupt_every = 1u << 14;
  // The progress watchdog: every watch_events events (a power of two, looked at on the
  // interrupt's branch) time must move by more than collapse_window, else StuckError
  // (engine.cpp). Changes no result.
  uint64_t watch_events = uint64_t(1) << 24;
  std::optional<WhiteNoiseParams> forcing;
  // Threads of the batch work (re-prediction after global kicks; 0 = all cores). Results
  // are bit for bit the same for any value.
  unsigned threads = 0;
  // The pair kernel of the batch re-prediction: Auto = vector (AVX2 if the CPU has it, else
  // the x86-64 baseline), or forced. Results are bit for bit the same for every choice.
  enum class Simd { Auto, Baseline, Scalar } simd = Simd::Auto;
  // Species (engine/species.hpp): empty = the monodisperse gas, on its own code path. Given,
  // the event loop, the batch kernels and the kicks run their species instances (chosen once
  // per engine), with contact at sigma_ij = (sigma_i + sigma_j) / 2 and cells at least
  // sigma_max wide; a kick gives the pair +-xi in momentum (velocity +-xi / m_s).
  Mixture mixture;
};

// Collisions per decade of the normal approach speed g_n / speed_unit: bin 0 below 1e-13
// (and g_n <= 0), bin k in [1e(k-14), 1e(k-13)) for k = 1..14, bin 15 at 10 and above.
inline constexpr int kSpeedBins = 16;
inline constexpr int kSpeedBinOffset = 14;  // bin k starts at 10^(k - kSpeedBinOffset)

// Cumulative counters since construction (the run driver takes differences).
struct EngineStats {
  uint64_t collisions = 0, guarded_collisions = 0, cell_crossings = 0, stale_events = 0;
  uint64_t tc_elastic = 0;  // collisions made elastic by the TC model
  std::array<uint64_t, kSpeedBins> approach_speed{};
  uint64_t kicks = 0, kick_events = 0, rebuilds = 0;
  double injected_energy = 0, dissipated_energy = 0;
  double virial = 0;       // sum over collisions of sigma_ij * |normal impulse| (pressure)
  double ke_integral = 0;  // integral of the total kinetic energy over time
};

struct CollisionRecord {
  double time;
  uint32_t id_a, id_b;
  double normal_speed = 0;  // g_n at contact (diagnostics; the reference test ignores it)
};

class Engine {
 public:
  // species[k]: the species of particle k (< p.mixture.size()); empty = all species 0.
  Engine(const EngineParams& p, const std::vector<Vec3>& pos, const std::vector<Vec3>& vel,
         double start_time = 0, uint64_t kick_step = 0, const std::vector<uint8_t>& species = {});
  // The engine that save_state() wrote, continuing bit for bit (p: the same parameters, but
  // F and the near-pair list parameters are taken from the state; a version-2 state, written
  // before the lists, runs without them; the species must be the state's, and a state
  // written before species is monodisperse). Throws std::invalid_argument if the bytes are not
  // such a state.
  Engine(const EngineParams& p, std::string_view state);
  ~Engine();  // out of line, as the moves: KickAhead is complete only in the engine's files
  Engine(Engine&&) noexcept;
  Engine& operator=(Engine&&) noexcept;

  // Wall clock, stop flags: returns true to interrupt advance_to(). It must not touch the engine.
  using Interrupt = std::function<bool()>;
  // Processes every event before t, then brings all particles to time t, and returns true.
  // If `interrupt` returns true first, returns false at once with the state untouched
  // (time() is that of the last event); the next call must ask for the same t and continues
  // exactly where this one stopped, as does an engine built from save_state() meanwhile.
  bool advance_to(double t, const Interrupt& interrupt = {});
  // The whole state, synchronised or not: particles with their own times, pending events and
  // stamps, cell lists, calendar, kick step, counters.
  std::string save_state() const;
  // The same bytes into w (which may stream them to a file, so that a checkpoint never holds
  // a copy of the state), and their exact number, known before writing (a length prefix).
  void save_state(codec::Writer& w) const;
  uint64_t state_bytes() const;
  double time() const { return t_now_; }
  uint32_t size() const { return n_; }
  const EngineStats& stats() const { return stats_; }
  double kinetic_energy() const;  // exact sum of m v^2 / 2, O(N)
  Vec3 momentum() const;          // exact sum of m v, O(N)
  // The species model as run (empty: monodisperse), and particle id's species (0 if none).
  const Mixture& mixture() const { return p_.mixture; }
  uint32_t species_of(uint32_t id) const { return mix_ ? species_[index_of_id_[id]] : 0; }
  Snapshot snapshot() const;  // positions and velocities at time()
  // The same positions and velocities indexed by id, into pos and vel (resized to N): what a
  // checkpoint stores, without the snapshot's copy.
  void state_by_id(std::vector<Vec3>& pos, std::vector<Vec3>& vel) const;
  // Particle `id`'s position (wrapped into [0, L)) and velocity at time(), as snapshot() gives
  // them: what a checkpoint streams without any copy of the state.
  void particle_by_id(uint32_t id, Vec3& pos, Vec3& vel) const;
  double box_length() const { return p_.box_length; }
  double noise_strength() const { return forcing_ ? forcing_->strength() : 0.0; }
  void set_noise_strength(double f);
  // Resume: put back the cumulative counters of the run that wrote the checkpoint.
  void restore_stats(const EngineStats& s) { stats_ = s; }
  uint64_t kick_step() const { return kick_step_; }
  double next_kick_time() const { return next_kick_; }
  // Windows the progress watchdog has judged since this engine was built or loaded: looks
  // every watch_events events, and segment starts, at which time had moved by more than it
  // asks (the first window after a load has no start and is not judged). A resumed state has
  // proven it is not stuck once this is > 0. Not state: no result depends on it.
  uint64_t progress_looks() const { return progress_looks_; }
  // Smallest pair distance over all pairs in units of the pair's contact distance sigma_ij
  // (< 1: an overlap), O(N^2): the overlap check of the tests.
  double min_pair_distance_all_pairs() const;
  size_t bytes() const;
  // Frees the scratch arrays of the kicks and the batch re-prediction (with global kicks ~80
  // bytes per particle on one thread, ~100 on more: pair slots, xi, the flattened order and
  // its copy of r and v, cell starts, and the draws made ahead); the next kick or rebuild
  // makes them again. For callers that need the memory between two advance_to() calls (the
  // run's correlation pass). Changes no result: scratch is no state.
  void release_scratch();
  unsigned threads() const { return pool_->size(); }
  const char* kernel_name() const;  // "avx2", "sse2" or "scalar": the pair kernel of rebuild()
  // Tests: record every collision into *log (nullptr = off).
  void set_collision_log(std::vector<CollisionRecord>* log) { log_ = log; }

 private:
  void setup();  // everything that follows from p_ and n_ alone
  template <class W>
  void write_state(W& w) const;  // the state's layout, into a codec::Writer or Counter
  void read_lists(codec::Reader& r, uint32_t version);  // the near-pair lists of a listed state
  // events (engine.cpp)
  // kMix: the species path (contact distances, masses and restitutions from the tables);
  // false: the monodisperse one, the code it always was. Chosen once per advance_to().
  template <bool kMix>
  bool run_events(const Interrupt& interrupt);
  void canonicalize(bool new_window = true);
  template <bool kMix>
  void collide(uint32_t i, uint32_t j, double t);
  template <bool kMix>
  void predict_apart(uint32_t p, uint32_t q);  // p's next event after colliding with q
  template <bool kMix>
  void cross(uint32_t i, double t);
  void system_event(double t);
  void check_collapse();
  // The watchdog (engine.cpp): time must move every watch_events events.
  void check_progress();
  double progress_least() const;  // the least time a window of events must move
  // prediction (predict.cpp)
  template <bool kMix>
  void predict_cells(uint32_t i, int axis, int dir, uint32_t skip);  // dir 0: all 27 cells
  void predict_crossing(uint32_t i);
  void schedule(uint32_t i);
  // Calendar leaf k: particle k's earlier event and, if it is a collision (run_events()
  // collides when t_coll <= t_cross), its partner as the word (else n_); for k = n_ the
  // system's (the next kick; kNever without forcing, whatever a restored state's unchecked
  // next_kick_ says).
  EventTree::Leaf calendar_leaf(uint32_t k) const {
    if (k < n_) {
      const Event& e = ev_[k];
      return e.t_coll <= e.t_cross ? EventTree::Leaf{e.t_coll, e.partner}
                                   : EventTree::Leaf{e.t_cross, n_};
    }
    return {forcing_ ? next_kick_ : EventTree::kNever, n_};
  }
  auto calendar_leaves() const {
    return [this](uint32_t k) { return calendar_leaf(k); };
  }
  void build_calendar() { tree_.build(calendar_leaves()); }
  // batches (rebuild.cpp)
  void sync_all(double t);

  void rebuild();
  void layers_in_two_phases(uint32_t chunks, const std::function<void(uint32_t)>& f);
  double flatten_layers(uint32_t z0, uint32_t z1, std::vector<uint32_t>& order);
  // near-pair lists (near_lists.cpp)
  void choose_lists(double vmax2);
  void build_lists(uint32_t chunks);
  void refresh_cells();  // after a listed interval: positions into [0, L), cells from them
  uint32_t wrapped_cell(Particle& a) const;      // a.r into [0, L); the cell of that position
  void move_to_cell(uint32_t k, uint32_t cell);  // onto the list of `cell` (if not already)
  // A collision of i and j at t made a speed pass the lists' bound: synchronise, re-predict all.
  template <bool kMix>
  void relist(double t, uint32_t i, uint32_t j);
  template <bool kMix>
  void predict_list(uint32_t i, uint32_t skip);  // against the near-pair list only
  template <bool kVector, bool kList, bool kMix>
  void offer_layer(uint32_t cz);
  template <bool kMix>
  void offer_layer_avx2(uint32_t cz);
  template <bool kMix>
  void offer_layer_sse2(uint32_t cz);
  template <bool kMix>
  void offer_layer_scalar(uint32_t cz);
  template <bool kMix>
  void offer_layer_avx2_list(uint32_t cz);
  template <bool kMix>
  void offer_layer_sse2_list(uint32_t cz);
  template <bool kMix>
  void offer_layer_scalar_list(uint32_t cz);
  void select_kernels();
  void reorder();
  void global_kick(double t, uint64_t step);
  void few_kicks(double t, uint64_t step);
  bool take_kicks_ahead(uint64_t step);
  void draw_kicks_ahead(uint64_t step);
  // helpers
  Vec3 position_now(const Particle& a) const;  // drifted to time(), wrapped into [0, L)
  void advance(Particle& a, double t) const {
    a.r += (t - a.t) * a.v;
    a.t = t;
  }
  Vec3 neighbor_shift(uint32_t cell, int dx, int dy, int dz, uint32_t& linear) const;
  void init_offsets();

  EngineParams p_;
  uint32_t n_;
  double e_;
  // The species path (p_.mixture given): the pair tables and each particle's species, by
  // array index (permuted with the particles; one byte, off the hot line).
  bool mix_ = false;
  PairTables pt_;
  std::vector<uint8_t, detail::HugeAlloc<uint8_t>> species_;
  std::vector<Particle, detail::HugeAlloc<Particle>> part_;
  std::vector<uint32_t, detail::HugeAlloc<uint32_t>>
      id_;  // stable label of the particle at each array index
  std::vector<Event, detail::HugeAlloc<Event>> ev_;
  std::vector<uint32_t, detail::HugeAlloc<uint32_t>> index_of_id_;
  CellGrid grid_;
  EventTree tree_;
  std::optional<WhiteNoise> forcing_;
  std::vector<uint32_t> kick_slots_, kick_ids_;
  std::vector<Vec3> kick_xi_;         // global_kick(): xi of each pair
  std::vector<uint32_t> cell_start_;  // rebuild(): first index into its order of each cell
  std::vector<std::vector<uint32_t>> chunk_order_;  // rebuild(): flattened order of chunks > 0
  BatchCopy batch_;                                 // rebuild(): r, v, cells in flattened order
  // The interval runs on near-pair lists (state: saved mid-interval): the lists, the bound
  // on |v|^2 they hold for, and their reach ((1 + delta)^2 - 1 on the gap |dr|^2 - 1).
  bool listed_ = false;
  NearList near_;
  // list_pad_: their reach beyond contact, delta with its round-off margin (the species path's
  // test |dr| < sigma_ij + pad; the monodisperse one's is list_gap_, (1 + pad)^2 - 1).
  double list_vb2_ = 0, list_gap_ = 0, list_pad_ = 0;
  std::unique_ptr<WorkerPool> pool_;  // threads of the batch work
  // Global kicks on more than one thread: the next kick's draws, made during the event loop
  // (engine/kick_ahead.hpp, kicks.cpp).
  struct KickAhead;
  std::unique_ptr<KickAhead> ahead_;
  // The kernel of rebuild() (select_kernels); [1]: the one that also makes near-pair lists.
  void (Engine::*offer_layer_[2])(uint32_t) = {nullptr, nullptr};
  int kernel_ = 0;  // 0 scalar, 1 sse2, 2 avx2
  EngineStats stats_;
  double t_now_ = 0, ke_ = 0;  // ke_: running total kinetic energy
  double horizon_ = EventTree::kNever;
  double next_kick_ = EventTree::kNever;
  double stop_ = EventTree::kNever;
  uint64_t kick_step_ = 0;
  uint64_t events_ = 0;
  uint64_t collisions_in_window_ = 0;  // collapse detector: collisions only, never kicks
  uint32_t rebuilds_since_reorder_ = 0;
  uint64_t segment_collisions_ = 0;  // collisions since the segment began (reorder_collisions)
  uint64_t segment_limit_ = 0;       // reorder_collisions, or never
  double collapse_t0_ = 0;
  // The watchdog's last look (not state: set at every segment start and state load).
  double watch_t0_ = 0;
  uint64_t progress_looks_ = 0;  // see progress_looks()
  bool in_segment_ = false;      // advance_to() was interrupted inside a segment towards target_
  double target_ = 0, segment_t0_ = 0;
  std::vector<CollisionRecord>* log_ = nullptr;
  std::vector<double> last_collision_;  // TC model: time of each id's last collision
  // Neighbour stencils (predict.cpp): dx, dy, dz of the 27 cells in scan order, of the 9
  // cells gained by a crossing along each axis and direction ([axis][dir > 0]), and their
  // linear offsets for interior cells.
  int8_t d27_[27][3], d9_[3][2][9][3];
  int32_t o27_[27], o9_[3][2][9];
};

}  // namespace grangas
