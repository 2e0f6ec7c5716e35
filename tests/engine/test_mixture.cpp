// The engine's species path: K identical unit species are the monodisperse gas bit for bit
// (cells, near-pair lists, few kicks); momentum is conserved to round-off and the kinetic
// energy's books balance with unequal masses; no pair ever overlaps at unequal diameters; an
// interrupted mixture resumes from its state bit for bit, and a state of other species is
// refused; the mixture Maxwellian has one temperature and no momentum; an elastic mixture of
// unequal masses relaxes to equal temperatures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "engine/engine.hpp"
#include "engine/initial_state.hpp"
#include "measure/blocking.hpp"

namespace grangas {
namespace {

enum class Drive { None, Global, Few };

struct MixSetup {
  EngineParams p;
  std::vector<Vec3> pos, vel;
  std::vector<uint8_t> species;
};

// N spheres of mixture mx (species drawn at random with a fixed seed) at volume fraction nu,
// on the lattice of the largest sphere, Maxwellian at T = 1.
MixSetup make(const Mixture& mx, uint32_t n, double nu, double e, Drive drive, double interval) {
  MixSetup s;
  std::mt19937_64 rng(4);
  std::vector<double> mass(n);
  double volume = 0;
  for (uint32_t k = 0; k < n; ++k) {
    s.species.push_back(uint8_t(rng() % mx.size()));
    const SpeciesParams& sp = mx.species[s.species.back()];
    mass[k] = sp.mass;
    volume += M_PI / 6 * sp.diameter * sp.diameter * sp.diameter;
  }
  s.p.box_length = std::cbrt(volume / nu);
  s.p.restitution = e;
  s.p.guard_speed = 1e-9;
  s.p.collapse_window = 0;
  s.p.reorder_every = 3;
  if (drive == Drive::None) s.p.reorder_interval = 0.7;
  if (drive == Drive::Global) s.p.forcing = WhiteNoiseParams{0.4, interval, n & ~1u, 9};
  if (drive == Drive::Few) s.p.forcing = WhiteNoiseParams{0.4, interval, 4, 9};
  s.p.mixture = mx;
  s.pos = lattice_positions(n, s.p.box_length, mx.max_diameter());
  s.vel = maxwellian_velocities(n, 1.0, 21, mass);
  return s;
}

// K = 3 identical unit species run through the species instances of every loop and kernel
// must give the monodisperse run's collisions, state and counters bit for bit: the species
// path's products reduce exactly to the monodisperse ones at sigma = m = 1.
void check_identical_species(Drive drive, double interval) {
  const Mixture mx{{{1, 1}, {1, 1}, {1, 1}}, {}};
  const MixSetup s = make(mx, 400, 0.2, 0.6, drive, interval);
  EngineParams mono = s.p;
  mono.mixture = {};
  for (unsigned threads : {1u, 2u}) {
    mono.threads = threads;
    EngineParams mixed = s.p;
    mixed.threads = threads;
    Engine a(mono, s.pos, s.vel), b(mixed, s.pos, s.vel, 0, 0, s.species);
    std::vector<CollisionRecord> la, lb;
    a.set_collision_log(&la);
    b.set_collision_log(&lb);
    for (double t : {0.8, 2.0, 4.5}) {
      a.advance_to(t);
      b.advance_to(t);
    }
    ASSERT_GT(la.size(), 2000u);
    ASSERT_EQ(la.size(), lb.size());
    for (size_t k = 0; k < la.size(); ++k) {
      ASSERT_EQ(la[k].time, lb[k].time) << "collision " << k;
      ASSERT_EQ(la[k].id_a, lb[k].id_a) << "collision " << k;
      ASSERT_EQ(la[k].id_b, lb[k].id_b) << "collision " << k;
    }
    const Snapshot sa = a.snapshot(), sb = b.snapshot();
    ASSERT_EQ(sa.id, sb.id);
    EXPECT_EQ(0, std::memcmp(sa.pos.data(), sb.pos.data(), sa.pos.size() * sizeof(Vec3)));
    EXPECT_EQ(0, std::memcmp(sa.vel.data(), sb.vel.data(), sa.vel.size() * sizeof(Vec3)));
    EXPECT_EQ(a.stats().dissipated_energy, b.stats().dissipated_energy);
    EXPECT_EQ(a.stats().injected_energy, b.stats().injected_energy);
    EXPECT_EQ(a.stats().virial, b.stats().virial);
    EXPECT_EQ(a.stats().ke_integral, b.stats().ke_integral);
    EXPECT_EQ(a.stats().cell_crossings, b.stats().cell_crossings);
    EXPECT_EQ(a.kinetic_energy(), b.kinetic_energy());
  }
}

TEST(Mixture, IdenticalSpeciesAreTheOneSpeciesRunBitForBit) {
  check_identical_species(Drive::None, 0);
  check_identical_species(Drive::Global, 0.01);  // near-pair lists
  check_identical_species(Drive::Global, 0.04);  // some intervals on cells
  check_identical_species(Drive::Few, 0.002);
}

const Mixture kSizes{{{1.0, 1.0}, {2.0, 8.0}}, {0.9, 0.6, 0.6, 0.4}};

// Every collision conserves sum m v exactly in exact arithmetic (impulses J / m_a and J / m_b
// on masses m_a, m_b), and so does every kick (+-xi in momentum); in doubles each adds an
// error of ~1e-16 of the pair's momentum. Over ~10^4 events of momenta ~sqrt(m T) the sum
// drifts by ~1e-16 sqrt(10^4) sum_k m_k |v_k| / sqrt(N) at most; bound 1e-12 of sum m |v|.
TEST(Mixture, MomentumConservedToRoundOff) {
  for (Drive drive : {Drive::None, Drive::Global, Drive::Few}) {
    MixSetup s = make(kSizes, 300, 0.2, 0.5, drive, drive == Drive::Few ? 0.002 : 0.01);
    Engine eng(s.p, s.pos, s.vel, 0, 0, s.species);
    auto scale = [&] {
      double sum = 0;
      const Snapshot snap = eng.snapshot();
      for (uint32_t k = 0; k < snap.id.size(); ++k)
        sum += eng.mixture().species[eng.species_of(snap.id[k])].mass * norm(snap.vel[k]);
      return sum;
    };
    const Vec3 p0 = eng.momentum();
    EXPECT_LT(norm(p0), 1e-12 * scale());
    eng.advance_to(25.0);
    ASSERT_GT(eng.stats().collisions, 2000u);
    EXPECT_LT(norm(eng.momentum() - p0), 1e-12 * scale()) << "drive " << int(drive);
    // The energy's books: E(t) - E(0) = injected - dissipated, to the round-off of the sums.
    const double e0 = 1.5 * 300;  // sum m v^2 / 2 at T = 1
    const EngineStats& st = eng.stats();
    EXPECT_NEAR(eng.kinetic_energy() - e0, st.injected_energy - st.dissipated_energy,
                1e-9 * (e0 + st.injected_energy + st.dissipated_energy));
    EXPECT_GT(st.dissipated_energy, 10.0);
  }
}

// Unequal diameters (ratio 2 and 3, nu = 0.3 and 0.25), on cells, on near-pair lists and with few
// kicks: the smallest pair distance over all pairs, in units of the pair's sigma_ij, is never below
// 1 (up to the round-off of a contact, 1e-9). Checked at many instants along the run.
TEST(Mixture, NoOverlapAtUnequalDiameters) {
  const Mixture wide{{{0.7, 0.3}, {2.1, 9.0}, {1.2, 1.0}}, {}};
  for (const Mixture* mx : {&kSizes, &wide})
    for (Drive drive : {Drive::None, Drive::Global, Drive::Few}) {
      MixSetup s = make(*mx, 256, mx == &kSizes ? 0.3 : 0.25, 0.7, drive,
                        drive == Drive::Few ? 0.002 : 0.01);
      Engine eng(s.p, s.pos, s.vel, 0, 0, s.species);
      for (int k = 1; k <= 20; ++k) {
        eng.advance_to(0.7 * k);
        ASSERT_GT(eng.min_pair_distance_all_pairs(), 1.0 - 1e-9) << "t = " << eng.time();
      }
      EXPECT_GT(eng.stats().collisions, 1500u);
    }
}

// A mixture interrupted at random event counts, its state saved and reloaded each time,
// follows the uninterrupted run bit for bit; a state of other species is refused.
TEST(Mixture, InterruptedMixtureResumesBitForBit) {
  for (Drive drive : {Drive::Global, Drive::None}) {
    MixSetup s = make(kSizes, 300, 0.2, 0.6, drive, 0.01);
    s.p.interrupt_every = 8;
    Engine a(s.p, s.pos, s.vel, 0, 0, s.species), b(s.p, s.pos, s.vel, 0, 0, s.species);
    std::mt19937_64 rng(5);
    int interruptions = 0;
    for (double t : {2.0, 6.0}) {
      a.advance_to(t);
      while (!b.advance_to(t, [&] { return rng() % 6 == 0; })) {
        ++interruptions;
        const std::string state = b.save_state();
        b = Engine(s.p, state);
        ASSERT_EQ(b.save_state(), state);
      }
    }
    EXPECT_GT(interruptions, 10);
    EXPECT_EQ(a.save_state(), b.save_state());
    EngineParams other = s.p;
    other.mixture.species[1].mass = 7.0;
    EXPECT_THROW(Engine(other, a.save_state()), std::invalid_argument);
    other.mixture = {};
    EXPECT_THROW(Engine(other, a.save_state()), std::invalid_argument);
  }
}

// The mixture Maxwellian: no momentum, sum m v^2 = 3 N T, and each species at T (its
// temperature m <v^2> / 3 has a relative error sqrt(2 / (3 N_s)) = 2.6 % at N_s = 1000:
// bound 4 standard errors).
TEST(Mixture, MaxwellianHasOneTemperature) {
  const uint32_t n = 2000;
  std::vector<double> mass(n);
  for (uint32_t k = 0; k < n; ++k) mass[k] = k % 2 ? 10.0 : 1.0;
  const auto v = maxwellian_velocities(n, 1.5, 3, mass);
  Vec3 p{0, 0, 0};
  double sum[2] = {0, 0}, total = 0;
  for (uint32_t k = 0; k < n; ++k) {
    p += mass[k] * v[k];
    sum[k % 2] += mass[k] * norm2(v[k]);
    total += mass[k] * norm2(v[k]);
  }
  EXPECT_LT(norm(p), 1e-10);
  EXPECT_NEAR(total / (3 * n), 1.5, 1e-12);
  for (double s : sum) EXPECT_NEAR(s / (3 * n / 2) / 1.5, 1.0, 4 * std::sqrt(2.0 / (3 * n / 2)));
}

// The exact limit e = 1: whatever the masses (1 and 10) and sizes, elastic collisions relax
// the species to one temperature. Started with the heavy species 4x hotter, after relaxing
// the ratio T_heavy / T_light sampled at 400 instants has a mean within 3 standard errors of
// 1 (blocking analysis: the samples are correlated; 3 se: a 0.3 % chance to fail by noise for
// a correct engine, and a fixed seed). A collision rule that ignored the masses would
// equalise the speeds instead: ratio 10.
TEST(Mixture, ElasticMixtureReachesEquipartition) {
  const Mixture mx{{{1.0, 1.0}, {1.4, 10.0}}, {}};
  MixSetup s = make(mx, 500, 0.15, 1.0, Drive::None, 0);
  Vec3 p{0, 0, 0};
  double total = 0;
  for (uint32_t k = 0; k < 500; ++k) {
    if (s.species[k] == 1) s.vel[k] *= 2.0;
    p += mx.species[s.species[k]].mass * s.vel[k];
    total += mx.species[s.species[k]].mass;
  }
  for (Vec3& v : s.vel) v -= (1.0 / total) * p;
  Engine eng(s.p, s.pos, s.vel, 0, 0, s.species);
  auto ratio = [&] {
    double sum[2] = {0, 0};
    uint32_t count[2] = {0, 0};
    const Snapshot snap = eng.snapshot();
    for (uint32_t k = 0; k < snap.id.size(); ++k) {
      const uint32_t sp = eng.species_of(snap.id[k]);
      sum[sp] += mx.species[sp].mass * norm2(snap.vel[k]);
      ++count[sp];
    }
    return (sum[1] / count[1]) / (sum[0] / count[0]);
  };
  EXPECT_GT(ratio(), 3.0);  // the start: 4x hotter
  eng.advance_to(30.0);
  std::vector<double> r;
  for (int k = 1; k <= 400; ++k) {
    eng.advance_to(30.0 + 0.5 * k);
    r.push_back(ratio());
  }
  const measure::Blocking b = measure::blocking(r);
  EXPECT_NEAR(b.mean, 1.0, 3 * b.se) << "se " << b.se;
  EXPECT_LT(b.se, 0.05);  // the check has teeth
  EXPECT_GT(eng.stats().collisions, 50000u);
}

TEST(Mixture, BadMixturesAreRefused) {
  MixSetup s = make(kSizes, 100, 0.1, 0.5, Drive::None, 0);
  EngineParams p = s.p;
  p.mixture.species[0].diameter = 0.19;  // size ratio above 10
  EXPECT_THROW(Engine(p, s.pos, s.vel, 0, 0, s.species), std::invalid_argument);
  p = s.p;
  p.mixture.restitution = {0.9, 0.6, 0.5, 0.4};  // not symmetric
  EXPECT_THROW(Engine(p, s.pos, s.vel, 0, 0, s.species), std::invalid_argument);
  p = s.p;
  std::vector<uint8_t> bad = s.species;
  bad[3] = 2;  // no such species
  EXPECT_THROW(Engine(p, s.pos, s.vel, 0, 0, bad), std::invalid_argument);
}

}  // namespace
}  // namespace grangas
