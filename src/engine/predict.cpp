// engine/predict.cpp — predicting one particle's next event (collisions and cell crossings).
#include <cmath>

#include "engine/engine.hpp"
#include "engine/pair_time.hpp"

namespace grangas {

Vec3 Engine::neighbor_shift(uint32_t cell, int dx, int dy, int dz, uint32_t& linear) const {
  const int m = int(grid_.per_side());
  const double l = p_.box_length;
  Vec3 shift{0, 0, 0};
  int c[3] = {int(CellGrid::coord(cell, 0)) + dx, int(CellGrid::coord(cell, 1)) + dy,
              int(CellGrid::coord(cell, 2)) + dz};
  for (int k = 0; k < 3; ++k) {
    if (c[k] < 0) {
      c[k] += m;
      shift[k] = -l;
    } else if (c[k] >= m) {
      c[k] -= m;
      shift[k] = l;
    }
  }
  linear = uint32_t(c[0] + m * (c[1] + m * c[2]));
  return shift;
}

void Engine::init_offsets() {
  int k = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx, ++k) {
        d27_[k][0] = int8_t(dx);
        d27_[k][1] = int8_t(dy);
        d27_[k][2] = int8_t(dz);
        o27_[k] = grid_.offset(dx, dy, dz);
      }
  for (int axis = 0; axis < 3; ++axis)
    for (int s = 0; s < 2; ++s) {
      k = 0;
      for (int u = -1; u <= 1; ++u)
        for (int w = -1; w <= 1; ++w, ++k) {
          int8_t* d = d9_[axis][s][k];
          d[axis] = int8_t(s ? 1 : -1);
          d[(axis + 1) % 3] = int8_t(u);
          d[(axis + 2) % 3] = int8_t(w);
          o9_[axis][s][k] = grid_.offset(d[0], d[1], d[2]);
        }
    }
}

// dir == 0: the full 27-cell neighbourhood, replacing the candidate. dir = +-1: only the
// 9 cells that became neighbours by crossing along `axis`; the old candidate is kept if
// earlier (its partner's validity is checked when it comes due). `skip` is never a partner.
// Cells are scanned in a fixed order and the first of equal times wins, as in every path.
// kMix: each candidate's contact distance from the pair table (its species byte, off the
// particle's line); else sigma = 1.
template <bool kMix>
void Engine::predict_cells(uint32_t i, int axis, int dir, uint32_t skip) {
  const Particle* __restrict part = part_.data();
  [[maybe_unused]] const uint8_t* __restrict species = species_.data();
  [[maybe_unused]] const double* __restrict sigma2 =
      kMix ? pt_.sigma2.data() + species_[i] * pt_.k : nullptr;
  const Particle a = part[i];
  Event& e = ev_[i];
  double best = dir == 0 ? EventTree::kNever : e.t_coll;
  uint32_t partner = CellGrid::kNone;
  const double t = t_now_, h = horizon_;
  const uint32_t* heads = grid_.heads();
  auto scan_list = [&](uint32_t j, const Vec3& shift) __attribute__((always_inline)) {
    for (; j != CellGrid::kNone; j = part[j].next) {
      if (j == i || j == skip) continue;
      // Only a time before the best so far matters: prune against it, not just the horizon.
      double tc;
      if constexpr (kMix)
        tc = detail::pair_time(a, part[j], shift, t, best < h ? best : h, sigma2[species[j]]);
      else
        tc = detail::pair_time(a, part[j], shift, t, best < h ? best : h);
      if (tc < best) {
        best = tc;
        partner = j;
        __builtin_prefetch(&ev_[j]);  // its stamp is read at the end
      }
    }
  };
  const int count = dir == 0 ? 27 : 9;
  const int8_t(*d)[3] = dir == 0 ? d27_ : d9_[axis][dir > 0];
  const int32_t* o = dir == 0 ? o27_ : o9_[axis][dir > 0];
  if (grid_.interior(a.cell)) {
    const Vec3 zero{0, 0, 0};
    const uint32_t* base = heads + grid_.linear(a.cell);
    uint32_t first[27];
    for (int k = 0; k < count; ++k) {
      first[k] = base[o[k]];
      if (first[k] != CellGrid::kNone) __builtin_prefetch(&part[first[k]]);
    }
    for (int k = 0; k < count; ++k) scan_list(first[k], zero);
  } else {
    for (int k = 0; k < count; ++k) {
      uint32_t lc;
      const Vec3 shift = neighbor_shift(a.cell, d[k][0], d[k][1], d[k][2], lc);
      scan_list(heads[lc], shift);
    }
  }
  if (partner != CellGrid::kNone) {  // a new candidate was found
    e.t_coll = best;
    e.partner = partner;
    e.partner_stamp = ev_[partner].stamp;
  } else if (dir == 0) {
    e.t_coll = EventTree::kNever;
  }
}

template void Engine::predict_cells<false>(uint32_t, int, int, uint32_t);
template void Engine::predict_cells<true>(uint32_t, int, int, uint32_t);

// Branch-free over the signs of v (unpredictable); the result is that of testing the axes in
// order 0, 1, 2 and keeping the first strictly earliest wall. A wall farther than the particle
// goes before the horizon (with a margin far above the round-off of x) cannot be crossed before
// it: its division is skipped, which changes t_cross in no case. In a heated run the horizon is
// the next kick, ~0.03 sigma of flight away, so this skips most divisions.
void Engine::predict_crossing(uint32_t i) {
  const Particle& a = part_[i];
  Event& e = ev_[i];
  const double w = grid_.width(), tn = t_now_;
  const double reach = (horizon_ - a.t) + 1e-9 * (std::abs(horizon_) + 1.0);
  double tk[3];
  for (int k = 0; k < 3; ++k) {
    const double v = a.v[k];
    const double c = double(CellGrid::coord(a.cell, k));
    const double wall = (c + (v > 0 ? 1.0 : 0.0)) * w;
    const double dist = wall - a.r[k];
    if (dist * v > 0 && std::abs(dist) > std::abs(v) * reach) {  // reaches it after the horizon
      tk[k] = EventTree::kNever;
      continue;
    }
    double x = a.t + dist / v;
    x = x < tn ? tn : x;  // a hair outside its cell by round-off: cross now
    tk[k] = v == 0 ? EventTree::kNever : x;
  }
  int axis = 0;
  double best = tk[0];
  if (tk[1] < best) best = tk[1], axis = 1;
  if (tk[2] < best) best = tk[2], axis = 2;
  e.t_cross = best < horizon_ ? best : EventTree::kNever;
  e.cross_axis = uint8_t(axis);
  e.cross_dir = int8_t(a.v[axis] > 0 ? 1 : -1);
}

void Engine::schedule(uint32_t i) {
  tree_.update(i, calendar_leaves());  // reads i's sibling too: the same line of ev_
}

}  // namespace grangas
