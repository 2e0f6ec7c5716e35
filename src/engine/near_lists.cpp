// engine/near_lists.cpp — intervals run on near-pair lists (engine/near_list.hpp): whether
// an interval can, the rows the batch found, predicting against them, and the way back to
// cells (re-binning after the interval, re-making everything when a speed passes the bound).
#include <algorithm>
#include <cmath>

#include "engine/engine.hpp"
#include "engine/pair_time.hpp"

namespace grangas {

// Whether the interval from now to the horizon runs on near-pair lists: with global kicks,
// if the reach the fastest particle (|v|^2 = vmax2) needs, with list_headroom, fits in the
// cells (pairs within 1 + delta are then in neighbouring cells: the batch finds them all).
void Engine::choose_lists(double vmax2) {
  listed_ = false;
  const double ht = horizon_ - t_now_;
  if (!(p_.list_skin > 0 && forcing_ && forcing_->global() && ht > 0 && ht < EventTree::kNever))
    return;
  const double vb = p_.list_headroom * std::sqrt(vmax2);
  const double delta = 2.0 * vb * ht;  // the reach of any pair at speeds <= vb
  // Cells round off at 1e-16; they are at least sigma_max (1 without species) wide.
  const double room = (grid_.width() - p_.mixture.max_diameter()) * (1 - 1e-9);
  if (!(delta <= room)) return;
  listed_ = true;
  list_vb2_ = std::max(vb * vb, vmax2);  // the fastest particle within it, round-off aside
  const double reach = 1.0 + delta * (1 + 1e-9) + 1e-12;  // no pair at exactly the bound lost
  list_gap_ = reach * reach - 1.0;
  list_pad_ = delta * (1 + 1e-9) + 1e-12;  // the species path's: |dr| < sigma_ij + pad
}

// The rows from the layers' pairs (rebuild(), after the offers), in the offers' two phases:
// layer z's pairs touch the rows of layers z and z + 1 only.
void Engine::build_lists(uint32_t chunks) {
  near_.reset(n_);
  layers_in_two_phases(chunks, [&](uint32_t z) { near_.count_layer(z); });
  near_.offsets_from_counts(n_);
  layers_in_two_phases(chunks, [&](uint32_t z) { near_.fill_layer(z); });
  pool_->run(chunks, [&](unsigned c) {
    near_.sort_rows(uint32_t(uint64_t(n_) * c / chunks), uint32_t(uint64_t(n_) * (c + 1) / chunks));
  });
}

// predict_cells for an interval run on near-pair lists: the partners are i's list, in its
// order. Positions are not wrapped during such an interval (there are no crossings), so the
// periodic image of each partner is the nearest one: list partners are less than a cell
// (>= sigma_max + delta) apart, and the box is at least 3 cells wide.
template <bool kMix>
void Engine::predict_list(uint32_t i, uint32_t skip) {
  const Particle* __restrict part = part_.data();
  [[maybe_unused]] const double* __restrict sigma2 =
      kMix ? pt_.sigma2.data() + species_[i] * pt_.k : nullptr;
  const Particle a = part[i];
  Event& e = ev_[i];
  double best = EventTree::kNever;
  uint32_t partner = CellGrid::kNone;
  const double t = t_now_, h = horizon_, l = p_.box_length, half = 0.5 * l;
  const uint32_t *p0 = near_.begin(i), *p1 = near_.end(i);
  for (const uint32_t* p = p0; p != p1; ++p) __builtin_prefetch(&part[*p]);
  for (const uint32_t* p = p0; p != p1; ++p) {
    const uint32_t j = *p;
    if (j == skip) continue;
    const Particle& b = part[j];
    Vec3 shift;
    for (int k = 0; k < 3; ++k) {
      const double d = b.r[k] - a.r[k];
      shift[k] = d > half ? -l : (d < -half ? l : 0.0);
    }
    double tc;
    if constexpr (kMix)
      tc = detail::pair_time(a, b, shift, t, best < h ? best : h, sigma2[species_[j]]);
    else
      tc = detail::pair_time(a, b, shift, t, best < h ? best : h);
    if (tc < best) {
      best = tc;
      partner = j;
    }
  }
  e.t_coll = best;
  if (partner != CellGrid::kNone) {
    e.partner = partner;
    e.partner_stamp = ev_[partner].stamp;
  }
}

// After an interval on near-pair lists (synchronised): the positions, which drifted up to
// delta / 2 out of their cells and of the box, wrapped into [0, L) and each particle moved to
// the cell of its position, in memory order.
void Engine::refresh_cells() {
  for (uint32_t k = 0; k < n_; ++k) move_to_cell(k, wrapped_cell(part_[k]));
}

uint32_t Engine::wrapped_cell(Particle& a) const {
  const double l = p_.box_length;
  for (int d = 0; d < 3; ++d) {
    if (a.r[d] < 0) a.r[d] += l;
    if (a.r[d] >= l) a.r[d] -= l;
  }
  return grid_.cell_of(a.r.x, a.r.y, a.r.z);
}

void Engine::move_to_cell(uint32_t k, uint32_t cell) {
  Particle& a = part_[k];
  if (cell == a.cell) return;
  grid_.remove(part_.data(), k, grid_.linear(a.cell));
  a.cell = cell;
  grid_.insert(part_.data(), k, grid_.linear(cell));
}

// A collision made a particle faster than the lists allow: from now on they might miss a
// pair. Synchronise at t, put the cells right and re-predict everyone (lists or cells again,
// as rebuild() decides for the rest of the interval). Rare: the bound has list_headroom.
template <bool kMix>
void Engine::relist(double t, uint32_t i, uint32_t j) {
  for (Particle& a : part_) advance(a, t);
  refresh_cells();
  listed_ = false;
  rebuild();
  // As after any collision, the pair that just separated is not offered to itself again (at
  // e = 0 it is left touching, and pair_time could give it a second contact now).
  predict_apart<kMix>(i, j);
  predict_apart<kMix>(j, i);
}

template void Engine::predict_list<false>(uint32_t, uint32_t);
template void Engine::predict_list<true>(uint32_t, uint32_t);
template void Engine::relist<false>(double, uint32_t, uint32_t);
template void Engine::relist<true>(double, uint32_t, uint32_t);

}  // namespace grangas
