// run/thermo.hpp — what one data-set interval measures from the engine's counters:
// temperature (Eq. 6), collision frequency, pressure (collisional virial), power balance.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/snapshot.hpp"
#include "engine/engine.hpp"

namespace grangas {

struct Thermo {
  double temperature = 0;          // Eq. 6 at the data-set time, mean velocity removed
  double mean_temperature = 0;     // time average over the interval (from the KE integral)
  double collision_frequency = 0;  // collisions per particle per unit time
  double pressure = 0;             // Z = p / (n T), T the interval average
  double injected_rate = 0, dissipated_rate = 0;  // energy per particle per unit time
  double momentum = 0;                            // |total momentum| at the data-set time
  double time = 0;  // the data-set time (off the kick phase, docs/measurements.md)
  // Collisions with g_n >= kFastSpeed sqrt(T) only: the frequency that does not count the
  // near-collapse recollisions that transfer almost nothing (docs/collapse.md).
  double collision_frequency_fast = 0;
  double guarded_fraction = 0, tc_fraction = 0;     // of the interval's collisions
  std::array<double, kSpeedBins> approach_speed{};  // the interval's collisions per decade of g_n
};

// The stated cut of collision_frequency_fast: 1e-3 sqrt(T) (a decade edge of the histogram).
inline constexpr double kFastSpeed = 1e-3;
inline constexpr int kFastSpeedBin = kSpeedBinOffset - 3;  // first bin at or above kFastSpeed

// Eq. 6: T = ⟨|v - ⟨v⟩|^2⟩ / 3.
inline double temperature_of(const std::vector<Vec3>& vel) {
  Vec3 m{0, 0, 0};
  for (const Vec3& v : vel) m += v;
  m *= 1.0 / vel.size();
  double s = 0;
  for (const Vec3& v : vel) s += norm2(v - m);
  return s / (3.0 * vel.size());
}

// A mixture's T = sum_i m_i |v_i - u|^2 / (3N), u the centre-of-mass velocity (T = sum x_s T_s).
inline double mixture_temperature_of(const Snapshot& snap) {
  Vec3 p{0, 0, 0};
  double m = 0;
  for (std::size_t i = 0; i < snap.vel.size(); ++i) {
    p += snap.species_mass[snap.species[i]] * snap.vel[i];
    m += snap.species_mass[snap.species[i]];
  }
  const Vec3 u = (1.0 / m) * p;
  double s = 0;
  for (std::size_t i = 0; i < snap.vel.size(); ++i)
    s += snap.species_mass[snap.species[i]] * norm2(snap.vel[i] - u);
  return s / (3.0 * snap.vel.size());
}

inline Thermo thermo_between(const EngineStats& a, const EngineStats& b, double dt, uint32_t n,
                             const Snapshot& snap, const Vec3& momentum) {
  Thermo t;
  t.temperature = snap.has_species() ? mixture_temperature_of(snap) : temperature_of(snap.vel);
  const double kint = b.ke_integral - a.ke_integral;
  t.mean_temperature = 2.0 * kint / (3.0 * n * dt);
  t.collision_frequency = 2.0 * double(b.collisions - a.collisions) / (n * dt);
  // p V = N T + (1/3 dt) sum sigma J, and N T dt = (2/3) int K dt, so Z = 1 + W / (2 int K dt).
  t.pressure = 1.0 + (b.virial - a.virial) / (2.0 * kint);
  t.injected_rate = (b.injected_energy - a.injected_energy) / (n * dt);
  t.dissipated_rate = (b.dissipated_energy - a.dissipated_energy) / (n * dt);
  t.momentum = norm(momentum);
  t.time = snap.time;
  const uint64_t coll = b.collisions - a.collisions;
  uint64_t fast = 0;
  for (int k = 0; k < kSpeedBins; ++k) {
    t.approach_speed[k] = double(b.approach_speed[k] - a.approach_speed[k]);
    if (k >= kFastSpeedBin) fast += b.approach_speed[k] - a.approach_speed[k];
  }
  t.collision_frequency_fast = 2.0 * double(fast) / (n * dt);
  t.guarded_fraction = coll ? double(b.guarded_collisions - a.guarded_collisions) / coll : 0.0;
  t.tc_fraction = coll ? double(b.tc_elastic - a.tc_elastic) / coll : 0.0;
  return t;
}

// Mean and sample standard deviation over data sets (the paper's error bar, Sec. II).
struct MeanStd {
  double mean = 0, std = 0;
};
inline MeanStd mean_std(const std::vector<double>& x) {
  MeanStd r;
  if (x.empty()) return r;
  for (double v : x) r.mean += v;
  r.mean /= x.size();
  if (x.size() > 1) {
    double s = 0;
    for (double v : x) s += (v - r.mean) * (v - r.mean);
    r.std = std::sqrt(s / (x.size() - 1));
  }
  return r;
}

}  // namespace grangas
