// engine/kicks.cpp — the kicks of the white-noise forcing (Sec. II): all particles at once
// (then one batch re-prediction) or a few, each re-predicted alone.
#include <algorithm>
#include <bit>
#include <vector>

#include "engine/engine.hpp"
#include "engine/kick_ahead.hpp"

namespace grangas {

// N_k comparable to N: each pair's xi drawn once (pairs split over the threads, or drawn
// ahead by the background thread when there is more than one thread), then every
// particle is brought to t and kicked (looking up its pair slot by id), then one batch
// re-prediction with the horizon at the next kick. The energy sums are taken over fixed
// blocks of kSumBlock particles in memory order and the block sums added in block order,
// so they do not depend on the number of threads.
// With species, xi is the pair's momentum change (Barrat & Trizac's equal random force on
// every grain): particle k's velocity changes by +-xi / m_k and its energy by
// m_k (v . dv + |dv|^2 / 2); with m = 1 these are the monodisperse numbers bit for bit.
void Engine::global_kick(double t, uint64_t step) {
  constexpr uint32_t kSumBlock = 4096;
  const uint32_t pairs = forcing_->pairs();
  const unsigned tasks = pool_->size();
  const bool drawn = take_kicks_ahead(step);  // by the background thread, during the event loop
  if (!drawn) {
    forcing_->select_all(step, kick_slots_);
    kick_xi_.resize(pairs);
    pool_->run(tasks, [&](unsigned c) {
      forcing_->kicks(step, kick_xi_.data(), uint32_t(uint64_t(pairs) * c / tasks),
                      uint32_t(uint64_t(pairs) * (c + 1) / tasks));
    });
    if (ahead_) forcing_->release_scratch();  // its permutation: the next draws are ahead's
  }
  stats_.ke_integral += ke_ * (t - t_now_);
  t_now_ = t;
  const uint32_t blocks = (n_ + kSumBlock - 1) / kSumBlock;
  std::vector<double> sum_v2(blocks, 0.0), gain(blocks, 0.0);
  const uint32_t* slots = kick_slots_.data();
  const Vec3* xi = kick_xi_.data();
  // After an interval on near-pair lists the positions drifted out of their cells: wrap them
  // and find their cells here (moves applied after, in memory order, as refresh_cells() would).
  const bool refresh = listed_;
  std::vector<std::vector<uint64_t>> moved(refresh ? tasks : 0);
  pool_->run(tasks, [&](unsigned c) {
    const uint32_t b1 = uint32_t(uint64_t(blocks) * (c + 1) / tasks);
    for (uint32_t b = uint32_t(uint64_t(blocks) * c / tasks); b < b1; ++b) {
      double s = 0, g = 0;
      const uint32_t k1 = std::min(n_, (b + 1) * kSumBlock);
      for (uint32_t k = b * kSumBlock; k < k1; ++k) {
        // The pair slots are random in memory: fetch the xi of the particle kAhead on early.
        constexpr uint32_t kAhead = 16;
        if (k + kAhead < n_) {
          const uint32_t ahead = slots[id_[k + kAhead]];
          if (ahead != WhiteNoise::kNotKicked) __builtin_prefetch(&xi[ahead >> 1]);
        }
        Particle& a = part_[k];
        advance(a, t);
        if (refresh) {
          const uint32_t cell = wrapped_cell(a);
          if (cell != a.cell) moved[c].push_back(uint64_t(k) << 32 | cell);
        }
        const uint32_t slot = slots[id_[k]];
        if (mix_) {
          const double m = pt_.mass[species_[k]];
          s += m * norm2(a.v);
          if (slot == WhiteNoise::kNotKicked) continue;
          const Vec3 dv =
              pt_.inv_mass[species_[k]] * ((slot & 1u) ? -xi[slot >> 1] : xi[slot >> 1]);
          g += m * (dot(a.v, dv) + 0.5 * norm2(dv));
          a.v += dv;
          continue;
        }
        s += norm2(a.v);
        if (slot == WhiteNoise::kNotKicked) continue;
        const Vec3 dv = (slot & 1u) ? -xi[slot >> 1] : xi[slot >> 1];
        g += dot(a.v, dv) + 0.5 * norm2(dv);
        a.v += dv;
      }
      sum_v2[b] = s;
      gain[b] = g;
    }
  });
  for (const auto& list : moved)
    for (uint64_t mv : list) move_to_cell(uint32_t(mv >> 32), uint32_t(mv));
  listed_ = false;
  double total_v2 = 0, total_gain = 0;
  for (uint32_t b = 0; b < blocks; ++b) total_v2 += sum_v2[b], total_gain += gain[b];
  ke_ = 0.5 * total_v2;  // the kinetic energy before the kick: drops the running round-off
  stats_.kicks += forcing_->kicked();
  stats_.injected_energy += total_gain;
  ke_ += total_gain;
  if (rebuilds_since_reorder_ >= p_.reorder_every) reorder();
  rebuild();
  if (ahead_) draw_kicks_ahead(step + 1);
}

// The draws for `step` made by the background thread, into kick_slots_ and kick_xi_: true
// only if that job finished (its last act is to name its step) with the strength of now
// (compared bit for bit). A job that failed leaves nothing to take; the caller draws in
// place, so an error of the helper never reaches the event loop.
bool Engine::take_kicks_ahead(uint64_t step) {
  if (!ahead_) return false;
  try {
    ahead_->task.wait();
  } catch (...) {
    ahead_->step = ~uint64_t(0);
    return false;
  }
  if (ahead_->step != step || std::bit_cast<uint64_t>(ahead_->noise.strength()) !=
                                  std::bit_cast<uint64_t>(forcing_->strength()))
    return false;
  kick_slots_.swap(ahead_->slots);
  kick_xi_.swap(ahead_->xi);
  return true;
}

// Starts drawing kick `step` on the background thread (idle: take_kicks_ahead waited for it).
void Engine::draw_kicks_ahead(uint64_t step) {
  KickAhead* k = ahead_.get();
  k->step = ~uint64_t(0);
  k->noise.set_strength(forcing_->strength());
  try {
    k->task.launch([k, step] {
      k->noise.select_all(step, k->slots);
      k->xi.resize(k->noise.pairs());
      k->noise.kicks(step, k->xi.data(), 0, k->noise.pairs());
      k->step = step;  // last: the buffers are complete
    });
  } catch (...) {  // no thread to be had: the next kick draws in place
  }
}

// Few particles per kick: kick them, then re-predict each; their stale partners are
// caught lazily by the stamps.
void Engine::few_kicks(double t, uint64_t step) {
  forcing_->select_few(step, kick_ids_);
  double gain = 0;
  for (uint32_t k = 0; k < kick_ids_.size(); ++k) {
    const uint32_t i = index_of_id_[kick_ids_[k]];
    Particle& a = part_[i];
    advance(a, t);
    const double m = mix_ ? pt_.mass[species_[i]] : 1.0;  // as global_kick()
    const Vec3 dv = (mix_ ? pt_.inv_mass[species_[i]] : 1.0) * forcing_->kick_for_slot(step, k);
    gain += m * (dot(a.v, dv) + 0.5 * norm2(dv));
    a.v += dv;
    ++ev_[index_of_id_[kick_ids_[k]]].stamp;
  }
  for (uint32_t id : kick_ids_) {
    const uint32_t i = index_of_id_[id];
    if (mix_)
      predict_cells<true>(i, 0, 0, CellGrid::kNone);
    else
      predict_cells<false>(i, 0, 0, CellGrid::kNone);
    predict_crossing(i);
    schedule(i);
  }
  stats_.kicks += kick_ids_.size();
  stats_.injected_energy += gain;
  ke_ += gain;
}

}  // namespace grangas
