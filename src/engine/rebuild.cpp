// engine/rebuild.cpp — whole-system batches: synchronise, reorder in space, and re-predict
// every particle (after a global kick or at the start of advance_to), split over threads.
#include <algorithm>
#include <cmath>
#include <functional>

#include "engine/engine.hpp"
#include "engine/pair_time.hpp"

namespace grangas {

namespace {

using v4d = double __attribute__((vector_size(32)));
using v4l = long long __attribute__((vector_size(32)));

// Four doubles from p (unaligned) into v (an out-parameter: a vector return value would
// change the ABI between the AVX2 and baseline instances).
[[gnu::always_inline]] inline void load4(v4d& v, const double* p) {
  __builtin_memcpy(&v, p, sizeof v);
}

// The least (time, partner index) wins. Both the time and the index are functions of the
// state alone, so the result does not depend on the order in which the pairs are offered:
// any split of the cells over threads gives the same candidates, bit for bit.
[[gnu::always_inline]] inline bool earlier(double tc, uint32_t j, double best, uint32_t partner) {
  return tc < best || (tc == best && j < partner);
}

}  // namespace

void Engine::sync_all(double t) {
  for (Particle& a : part_) advance(a, t);
  stats_.ke_integral += ke_ * (t - t_now_);
  t_now_ = t;
  ke_ = kinetic_energy();  // drop the round-off of the running total
  // Between segments the state is the one of cells and crossings (what a checkpoint checks).
  if (listed_) refresh_cells();
  listed_ = false;
}

// Sort the arrays by (cell, id): neighbours in space become neighbours in memory, which is
// what bounds the speed at large N (memory latency). The order depends on the state alone.
void Engine::reorder() {
  std::vector<uint64_t> key(n_);
  for (uint32_t k = 0; k < n_; ++k) key[k] = uint64_t(grid_.linear(part_[k].cell)) << 32 | id_[k];
  std::sort(key.begin(), key.end());
  // In-place permutation by cycles: position k receives the particle with the k-th key.
  std::vector<uint32_t>& src = kick_slots_;  // reused as scratch
  src.resize(n_);
  for (uint32_t k = 0; k < n_; ++k) src[k] = index_of_id_[uint32_t(key[k])];
  std::vector<uint64_t>().swap(key);
  if (mix_) {  // the species bytes follow their particles (a copy: one byte each)
    const std::vector<uint8_t> old(species_.begin(), species_.end());
    for (uint32_t k = 0; k < n_; ++k) species_[k] = old[src[k]];
  }
  for (uint32_t k = 0; k < n_; ++k) {
    if (src[k] == CellGrid::kNone || src[k] == k) continue;
    const Particle tmp = part_[k];
    const uint32_t tmp_id = id_[k];
    uint32_t j = k;
    for (;;) {
      const uint32_t s = src[j];
      src[j] = CellGrid::kNone;
      if (s == k) {
        part_[j] = tmp;
        id_[j] = tmp_id;
        break;
      }
      part_[j] = part_[s];
      id_[j] = id_[s];
      j = s;
    }
  }
  grid_.clear();
  for (uint32_t k = n_; k-- > 0;) {  // inserting backwards makes lists run in memory order
    index_of_id_[id_[k]] = k;
    grid_.insert(part_.data(), k, grid_.linear(part_[k].cell));
  }
  rebuilds_since_reorder_ = 0;
}

// Appends the cell lists of z-layers [z0, z1) in cell order to `order` (emptied first) and
// sets cell_start_ of those cells relative to it; resets the events of those particles and
// returns their largest |v|^2.
double Engine::flatten_layers(uint32_t z0, uint32_t z1, std::vector<uint32_t>& order) {
  const uint32_t m = grid_.per_side(), per_layer = m * m;
  const Particle* __restrict part = part_.data();
  Event* __restrict ev = ev_.data();
  const uint32_t* heads = grid_.heads();
  uint32_t* __restrict start = cell_start_.data();
  order.clear();  // keeps its capacity: no allocation after the first rebuild
  double vmax2 = 0;
  for (uint32_t lc = z0 * per_layer; lc < z1 * per_layer; ++lc) {
    start[lc] = uint32_t(order.size());
    for (uint32_t i = heads[lc]; i != CellGrid::kNone; i = part[i].next) {
      order.push_back(i);
      Event& e = ev[i];
      e.stamp = 0;
      e.partner_stamp = 0;
      e.t_coll = EventTree::kNever;
      const double v2 = norm2(part[i].v);
      vmax2 = v2 > vmax2 ? v2 : vmax2;
    }
  }
  return vmax2;
}

// Offers every pair of z-layer cz's forward half-stencil: a cell against itself, then
// (+1, 0, 0), then the rows (dy, dz) = (1, 0), (-1, 1), (0, 1), (1, 1), each with
// dx = -1, 0, 1. The three cells of a row are one contiguous range of the flattened order
// (split only at the x faces of the box, where rows wrap). Touches the events of layers cz
// and cz + 1 only.
// kMix: contact at sigma_ij from each pair's species (scalar: the pair table; vector: the
// batch copy's radii, (r_i + r_j)^2, the same bits as the table's entry).
template <bool kVector, bool kList, bool kMix>
[[gnu::always_inline]] inline void Engine::offer_layer(uint32_t cz) {
  const double t = t_now_, h = horizon_;
  const uint32_t m = grid_.per_side();
  const Particle* __restrict part = part_.data();
  Event* __restrict ev = ev_.data();
  const uint32_t* __restrict order = kick_slots_.data();
  const uint32_t* __restrict start = cell_start_.data();

  // i against j, shifted by `shift`; pair_time gives kNever or a time before the horizon.
  [[maybe_unused]] const uint8_t* __restrict species = species_.data();
  [[maybe_unused]] const double* __restrict sigma2 = pt_.sigma2.data();
  [[maybe_unused]] const uint32_t nk = pt_.k;
  auto offer = [&](uint32_t i, uint32_t j, const Vec3& shift, double& best, uint32_t& partner)
      __attribute__((always_inline)) {
    double tc;
    if constexpr (kMix)
      tc = detail::pair_time(part[i], part[j], shift, t, h, sigma2[species[i] * nk + species[j]]);
    else
      tc = detail::pair_time(part[i], part[j], shift, t, h);
    if (__builtin_expect(tc < EventTree::kNever, 0)) {
      if (earlier(tc, j, best, partner)) {
        best = tc;
        partner = j;
      }
      Event& f = ev[j];
      if (earlier(tc, i, f.t_coll, f.partner)) {
        f.t_coll = tc;
        f.partner = i;
      }
    }
  };
  // The particle at flattened index a (array index i, best candidate so far best/partner)
  // against flattened indices [b0, b1), all shifted by `shift`. Vector kernels: four
  // candidates at a time from the flattened copy (contiguous loads, lanes past b1 masked; the
  // first four are tested even when the range is empty: no branch on that, not measured alone),
  // computing only pair_time's pruning test with the same IEEE operations in the same order
  // and no FMA (the state is synchronised, so the drift terms are exact zeros): the same
  // verdict as the scalar test. The few pairs that pass go through pair_time itself, so the
  // candidates are the scalar loop's bit for bit.
  const BatchCopy::Arrays c = batch_.arrays();
  const double ht = h - t, near_gap = list_gap_;
  [[maybe_unused]] const double pad = list_pad_;
  auto offer_range = [&](uint32_t a, uint32_t i, double& best, uint32_t& partner, uint32_t b0,
                         uint32_t b1, const Vec3& shift) __attribute__((always_inline)) {
    if constexpr (kVector) {
      const double ax = c.x[a], ay = c.y[a], az = c.z[a];
      const double avx = c.vx[a], avy = c.vy[a], avz = c.vz[a];
      const v4l lane = {0, 1, 2, 3};
      uint32_t b = b0;
      do {
        v4d xb, yb, zb;
        load4(xb, c.x + b), load4(yb, c.y + b), load4(zb, c.z + b);
        const v4d dx = (xb + shift.x) - ax, dy = (yb + shift.y) - ay, dz = (zb + shift.z) - az;
        const v4d r2 = (dx * dx + dy * dy) + dz * dz;
        v4d gap, sab;  // sab: sigma_ab per lane (species path)
        if constexpr (kMix) {
          load4(sab, c.rad + b);
          sab = sab + c.rad[a];
          gap = r2 - sab * sab;
        } else {
          gap = r2 - 1.0;
        }
        const v4l valid = lane < (long long)(b1 - b);
        // The approach test: pair_time's prune, from the velocities.
        auto passing = [&](const v4l& among) __attribute__((always_inline)) {
          v4d vxb, vyb, vzb;
          load4(vxb, c.vx + b), load4(vyb, c.vy + b), load4(vzb, c.vz + b);
          const v4d ux = vxb - avx, uy = vyb - avy, uz = vzb - avz;
          const v4d bb = (dx * ux + dy * uy) + dz * uz;
          return (bb < 0.0) & (gap <= (-2.0 * bb) * ht) & among;
        };
        if constexpr (kList) {
          // The pairs of the near-pair lists (gap < (1 + delta)^2 - 1). Only they can collide
          // before the horizon (1 + delta > 1 + 2 v_max (h - t) by the headroom), so the
          // approach test is made for them only: the pairs it drops, pair_time would give
          // kNever. Most steps have none.
          v4l near;
          if constexpr (kMix) {
            const v4d reach = sab + pad;
            near = (r2 < reach * reach) & valid;
          } else {
            near = (gap < near_gap) & valid;
          }
          if ((near[0] | near[1] | near[2] | near[3]) != 0) {
            for (int l = 0; l < 4; ++l)
              if (near[l]) near_.add(cz, i, order[b + l]);
            const v4l pass = passing(near);
            if ((pass[0] | pass[1] | pass[2] | pass[3]) != 0)
              for (int l = 0; l < 4; ++l)
                if (pass[l]) offer(i, order[b + l], shift, best, partner);
          }
        } else {
          const v4l pass = passing(valid);
          if (__builtin_expect((pass[0] | pass[1] | pass[2] | pass[3]) != 0, 0))
            for (int l = 0; l < 4; ++l)
              if (pass[l]) offer(i, order[b + l], shift, best, partner);
        }
        b += 4;
      } while (b < b1);
    } else {
      for (uint32_t b = b0; b < b1; ++b) {
        if constexpr (kList) {  // the vector kernels' gap, with the same operations
          const double dx = (c.x[b] + shift.x) - c.x[a], dy = (c.y[b] + shift.y) - c.y[a],
                       dz = (c.z[b] + shift.z) - c.z[a];
          if constexpr (kMix) {
            const double reach = (c.rad[b] + c.rad[a]) + pad;
            if (!((dx * dx + dy * dy) + dz * dz < reach * reach)) continue;
          } else {
            if (!(((dx * dx + dy * dy) + dz * dz) - 1.0 < near_gap)) continue;
          }
          near_.add(cz, i, order[b]);
        }
        offer(i, order[b], shift, best, partner);
      }
    }
  };
  const double l = p_.box_length;
  auto wrap = [&](uint32_t c, int d, double& shift) {
    int x = int(c) + d;
    shift = 0;
    if (x < 0) {
      x += int(m);
      shift = -l;
    } else if (x >= int(m)) {
      x -= int(m);
      shift = l;
    }
    return uint32_t(x);
  };
  // One pass over the layer's particles (not its cells: over half of them are empty, and a
  // branch on that is a coin toss). In cell order, each particle against the rest of its own
  // cell and the (+1, 0, 0) cell (one contiguous range unless x wraps), then the rows.
  static constexpr int kRows[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  const Vec3 zero{0, 0, 0};
  const uint32_t layer = cz * m * m;
  const uint32_t f1 = start[layer + m * m];
  for (uint32_t a = start[layer]; a < f1; ++a) {
    const uint32_t i = order[a];
    const uint32_t cell = c.cell[a];
    const uint32_t cx = CellGrid::coord(cell, 0), cy = CellGrid::coord(cell, 1);
    const uint32_t lin = layer + m * cy + cx;
    double best = ev[i].t_coll;
    uint32_t partner = ev[i].partner;
    if (cx + 1 < m) {
      offer_range(a, i, best, partner, a + 1, start[lin + 2], zero);
    } else {
      offer_range(a, i, best, partner, a + 1, start[lin + 1], zero);
      const Vec3 shift{l, 0, 0};
      offer_range(a, i, best, partner, start[lin - cx], start[lin - cx + 1], shift);
    }
    const bool x_inner = cx - 1u < m - 2u;
    for (const auto& row : kRows) {
      Vec3 shift = zero;
      const uint32_t ny = wrap(cy, row[0], shift.y), nz = wrap(cz, row[1], shift.z);
      const uint32_t base = m * (ny + m * nz);
      if (x_inner) {
        offer_range(a, i, best, partner, start[base + cx - 1], start[base + cx + 2], shift);
      } else {
        for (int dx = -1; dx <= 1; ++dx) {
          const uint32_t nx = wrap(cx, dx, shift.x);
          offer_range(a, i, best, partner, start[base + nx], start[base + nx + 1], shift);
        }
      }
    }
    ev[i].t_coll = best;
    ev[i].partner = partner;
  }
}

// The three instances of offer_layer, chosen once per engine (select_kernels()): the vector
// one compiled for AVX2 and for the x86-64 baseline (SSE2), and the plain scalar loop
// ([1]: also making the near-pair lists), each for the monodisperse and the species path.
template <bool kMix>
__attribute__((target("avx2"))) void Engine::offer_layer_avx2(uint32_t cz) {
  offer_layer<true, false, kMix>(cz);
}
template <bool kMix>
__attribute__((target("avx2"))) void Engine::offer_layer_avx2_list(uint32_t cz) {
  offer_layer<true, true, kMix>(cz);
}
template <bool kMix>
void Engine::offer_layer_sse2(uint32_t cz) {
  offer_layer<true, false, kMix>(cz);
}
template <bool kMix>
void Engine::offer_layer_sse2_list(uint32_t cz) {
  offer_layer<true, true, kMix>(cz);
}
template <bool kMix>
void Engine::offer_layer_scalar(uint32_t cz) {
  offer_layer<false, false, kMix>(cz);
}
template <bool kMix>
void Engine::offer_layer_scalar_list(uint32_t cz) {
  offer_layer<false, true, kMix>(cz);
}

void Engine::select_kernels() {
  using K = void (Engine::*)(uint32_t);
  const K k[2][3][2] = {
      {{&Engine::offer_layer_scalar<false>, &Engine::offer_layer_scalar_list<false>},
       {&Engine::offer_layer_sse2<false>, &Engine::offer_layer_sse2_list<false>},
       {&Engine::offer_layer_avx2<false>, &Engine::offer_layer_avx2_list<false>}},
      {{&Engine::offer_layer_scalar<true>, &Engine::offer_layer_scalar_list<true>},
       {&Engine::offer_layer_sse2<true>, &Engine::offer_layer_sse2_list<true>},
       {&Engine::offer_layer_avx2<true>, &Engine::offer_layer_avx2_list<true>}}};
  const int pick = p_.simd == EngineParams::Simd::Scalar                                        ? 0
                   : p_.simd == EngineParams::Simd::Baseline || !__builtin_cpu_supports("avx2") ? 1
                                                                                                : 2;
  offer_layer_[0] = k[mix_][pick][0];
  offer_layer_[1] = k[mix_][pick][1];
  kernel_ = pick;
}

const char* Engine::kernel_name() const {
  return kernel_ == 0 ? "scalar" : kernel_ == 1 ? "sse2" : "avx2";
}

// f(z) for every z-layer on the batch's chunks of >= 2 layers: first all but each chunk's
// last layer, then (after the pool's join) the last ones. Work on layer z that touches only
// layers z and z + 1 is then never done on two threads at once.
void Engine::layers_in_two_phases(uint32_t chunks, const std::function<void(uint32_t)>& f) {
  const uint32_t m = grid_.per_side();
  auto layer0 = [&](uint32_t c) { return uint32_t(uint64_t(m) * c / chunks); };
  pool_->run(chunks, [&](unsigned c) {
    for (uint32_t z = layer0(c); z + 1 < layer0(c + 1); ++z) f(z);
  });
  pool_->run(chunks, [&](unsigned c) { f(layer0(c + 1) - 1); });
}

// Re-predict every particle from the synchronised state; each pair of neighbouring cells is
// visited once and its time offered to both particles. The z-layers are split into one
// contiguous chunk of >= 2 layers per thread. Layer z writes the events of layers z and
// z + 1, so the chunks first offer all but their last layer (disjoint events), then, after
// the pool's join, their last layer (touching their own last and the next chunk's first).
// With earlier() the candidates do not depend on this split.
void Engine::rebuild() {
  horizon_ = stop_;
  if (forcing_ && forcing_->global()) horizon_ = std::min(horizon_, next_kick_);
  const uint32_t m = grid_.per_side(), cells = m * m * m;
  const uint32_t chunks = std::max(1u, std::min(pool_->size(), m / 2));
  auto layer0 = [&](uint32_t c) { return uint32_t(uint64_t(m) * c / chunks); };
  // The flattened order goes to kick_slots_ (scratch: the kicks are done with it); chunk 0
  // writes there directly, the others aside first.
  cell_start_.resize(size_t(cells) + 1);
  chunk_order_.resize(chunks);
  kick_slots_.reserve(n_);  // at once, not by doubling, after release_scratch()
  std::vector<uint32_t> count(chunks + 1, 0);
  std::vector<double> chunk_vmax2(chunks, 0.0);  // the fastest |v|^2 of each chunk
  pool_->run(chunks, [&](unsigned c) {
    std::vector<uint32_t>& out = c ? chunk_order_[c] : kick_slots_;
    chunk_vmax2[c] = flatten_layers(layer0(c), layer0(c + 1), out);
    count[c + 1] = uint32_t(out.size());
  });
  for (uint32_t c = 0; c < chunks; ++c) count[c + 1] += count[c];
  choose_lists(*std::max_element(chunk_vmax2.begin(), chunk_vmax2.end()));
  kick_slots_.resize(n_);
  cell_start_[cells] = n_;
  batch_.resize(n_, mix_);
  pool_->run(chunks, [&](unsigned c) {
    const uint32_t base = count[c];
    if (c > 0) {
      std::copy_n(chunk_order_[c].data(), count[c + 1] - base, kick_slots_.data() + base);
      for (uint32_t lc = layer0(c) * m * m; lc < layer0(c + 1) * m * m; ++lc)
        cell_start_[lc] += base;
    }
    // The kernels' copy; drifted to t_now_ (a no-op: the state is synchronised). And the
    // crossings: none on lists.
    for (uint32_t k = base; k < count[c + 1]; ++k) {
      const uint32_t i = kick_slots_[k];
      const Particle& a = part_[i];
      batch_.set(k, a.r + (t_now_ - a.t) * a.v, a.v, a.cell);
      if (mix_) batch_.set_radius(k, pt_.radius[species_[i]]);
      if (listed_) {
        Event& e = ev_[i];
        e.t_cross = EventTree::kNever;
        e.cross_axis = 0;
        e.cross_dir = 1;
      } else {
        predict_crossing(i);
      }
    }
  });
  const auto offer = offer_layer_[listed_];
  if (listed_) near_.prepare(m);
  layers_in_two_phases(chunks, [&](uint32_t z) { (this->*offer)(z); });
  if (listed_) build_lists(chunks);
  // The calendar's bottom level in parallel (pairs of leaves, read from the events).
  const uint32_t pairs = tree_.pairs();
  pool_->run(chunks, [&](unsigned c) {
    tree_.build_pairs(uint32_t(uint64_t(pairs) * c / chunks),
                      uint32_t(uint64_t(pairs) * (c + 1) / chunks), calendar_leaves());
  });
  tree_.build_upper();
  // Without global kicks a batch comes only at the start of a segment (after N collisions or
  // 2 tau, ~10^6 events at the paper's N): its copy is not worth its 52 B/particle in between.
  if (!(forcing_ && forcing_->global())) batch_.release();
  ++stats_.rebuilds;
  ++rebuilds_since_reorder_;
}

}  // namespace grangas
