// tests/dsmc/test_dsmc_mixture.cpp — the DSMC of mixtures: one unit species through the
// mixture path is the one-species solver bit for bit; threads do not change a mixture's bits;
// momentum and the energy balance; the noise heats species s at 2F / m_s; the exact limit
// e = 1 (equipartition for masses 1 and 10); free cooling and white-noise heating against the
// Maxwellian-approximation theory (theory/mixture.hpp). Tolerances are derived beside each.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "dsmc/dsmc_mixture_runs.hpp"
#include "dsmc/mixture.hpp"
#include "dsmc/run_dsmc.hpp"
#include "dsmc/simulate.hpp"
#include "dsmc/solver.hpp"
#include "engine/initial_state.hpp"
#include "measure/blocking.hpp"
#include "theory/mixture.hpp"
#include "util/test_util.hpp"

namespace grangas::dsmc {
namespace {

using testing::binary;

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (std::bit_cast<uint64_t>(a[i][c]) != std::bit_cast<uint64_t>(b[i][c])) return false;
  return true;
}

// The monodisperse solver and the same gas as a mixture of one unit species (its pair rule
// from solver_mixture: weight chi/chi = 1, kick (1 + e) * (1/2), loss (1 - e^2)/2 * (1/2)),
// heated and in scaled free cooling, several groups, 1 and 2 threads.
TEST(DsmcMixture, OneUnitSpeciesIsTheOneSpeciesSolverBitForBit) {
  for (const bool heated : {true, false})
    for (const int threads : {1, 2}) {
      SolverParams p;
      p.restitution = 0.7;
      p.rate_prefactor = 0.3;
      p.strength = heated ? 0.05 : 0.0;
      p.dt = 0.05;
      p.group_size = 700;
      p.seed = 17;
      p.threads = threads;
      const std::vector<Vec3> v0 = maxwellian_velocities(3000, 1.0, 4);
      Solver mono(p, v0);
      DsmcMixture one;
      one.species = {{1.0, 1.0, 1.0}};
      one.counts = {3000};
      one.restitution = {0.7};
      SolverParams q = p;
      double unused = 0;
      q.mixture = solver_mixture(mixture_state(one, 0.1), unused);
      ASSERT_EQ(q.mixture.pairs.weight[0], 1.0);
      Solver mix(q, v0, species_labels(one.counts));
      for (int k = 0; k < 40; ++k) {
        mono.advance(5);
        mix.advance(5);
        if (!heated) {
          mono.rescale(std::sqrt(1.0 / mono.temperature()));
          mix.rescale(std::sqrt(1.0 / mix.temperature()));
        }
      }
      EXPECT_TRUE(same_bits(mono.velocities(), mix.velocities())) << heated << threads;
      EXPECT_EQ(std::bit_cast<uint64_t>(mono.kinetic_energy()),
                std::bit_cast<uint64_t>(mix.kinetic_energy()));
      EXPECT_EQ(std::bit_cast<uint64_t>(mono.temperature()),
                std::bit_cast<uint64_t>(mix.temperature()));
      EXPECT_EQ(mono.stats().collisions, mix.stats().collisions);
      EXPECT_GT(mono.stats().collisions, 5000u);
      EXPECT_EQ(std::bit_cast<uint64_t>(mono.stats().dissipated_energy),
                std::bit_cast<uint64_t>(mix.stats().dissipated_energy));
      EXPECT_EQ(std::bit_cast<uint64_t>(mono.stats().injected_energy),
                std::bit_cast<uint64_t>(mix.stats().injected_energy));
    }
}

SolverParams mixture_params(const DsmcMixture& mx, double nu, double strength, double dt,
                            int threads) {
  SolverParams p;
  p.strength = strength;
  p.dt = dt;
  p.group_size = 1500;
  p.seed = 23;
  p.threads = threads;
  p.mixture = solver_mixture(mixture_state(mx, nu), p.rate_prefactor);
  return p;
}

std::vector<Vec3> start(const DsmcMixture& mx, uint64_t seed) {
  const std::vector<uint8_t> labels = species_labels(mx.counts);
  uint32_t n = 0;
  for (uint32_t c : mx.counts) n += c;
  return maxwellian_velocities(n, 1.0, seed, particle_masses(labels, mx.species));
}

TEST(DsmcMixture, ThreadsDoNotChangeTheResult) {
  const DsmcMixture mx = binary(1.0, 1.0, 1.5, 10.0, 0.8, 2500, 1500);
  std::vector<Vec3> out[2];
  double ke[2];
  for (int t : {1, 2}) {
    Solver s(mixture_params(mx, 0.05, 0.2, 0.05, t), start(mx, 3), species_labels(mx.counts));
    s.advance(200);
    out[t - 1] = s.velocities();
    ke[t - 1] = s.kinetic_energy();
  }
  EXPECT_TRUE(same_bits(out[0], out[1]));
  EXPECT_EQ(std::bit_cast<uint64_t>(ke[0]), std::bit_cast<uint64_t>(ke[1]));
}

// Sum m v is kept to round-off (1e-11 of sum m |v|, ~1e4 steps of ~1e-16 relative error per
// particle update), and E(t) - E(0) = injected - dissipated to round-off.
TEST(DsmcMixture, MomentumAndEnergyBalance) {
  const DsmcMixture mx = binary(1.0, 1.0, 2.0, 8.0, 0.6, 2000, 2000);
  Solver s(mixture_params(mx, 0.1, 0.3, 0.05, 2), start(mx, 5), species_labels(mx.counts));
  const double e0 = s.kinetic_energy();
  s.advance(400);
  double scale = 0, ke = 0;
  for (size_t i = 0; i < s.velocities().size(); ++i) {
    const double m = mx.species[s.species()[i]].mass;
    scale += m * norm(s.velocities()[i]);
    ke += 0.5 * m * norm2(s.velocities()[i]);
  }
  EXPECT_LT(norm(s.momentum()), 1e-11 * scale);
  EXPECT_NEAR(ke, s.kinetic_energy(), 1e-10 * ke);
  EXPECT_NEAR(ke - e0, s.stats().injected_energy - s.stats().dissipated_energy, 1e-9 * ke);
  EXPECT_GT(s.stats().collisions, 20000u);
}

// The equal random force: without collisions species s heats as dT_s/dt = 2F / m_s. T_s(t) of
// N_s = 20000 grains: the increment's Gaussian sum has relative error sqrt(2 / (3 N_s)) = 0.6 %
// of T_s at t = 1 (F = 0.5, m = 1: T 1 -> 2; m = 10: T 1 -> 1.1), so 5 sigma is 3 % of the
// change for m = 1 and (0.6 % of 1.1) / 0.1 = 6.6 % -> 35 % for m = 10 at 5 sigma: the
// heavy species is checked at a larger F instead (the light one's 3 % bound as well).
TEST(DsmcMixture, NoiseHeatsEachSpeciesAt2FOverM) {
  DsmcMixture mx = binary(1.0, 1.0, 1.0, 10.0, 1.0, 20000, 20000);
  SolverParams p = mixture_params(mx, 0.01, 5.0, 0.01, 2);
  p.rate_prefactor = 0;  // no collisions
  Solver s(p, start(mx, 7), species_labels(mx.counts));
  s.advance(100);  // t = 1
  const SpeciesMoments m = species_moments(s.velocities(), s.species(), {1.0, 10.0});
  // T_s = 1 + 2 F t / m_s: 11 and 2; relative sampling error sqrt(2 / (3 N_s)) of T_s.
  const double err = std::sqrt(2.0 / (3 * 20000.0));
  EXPECT_NEAR(m.temperature[0], 11.0, 5 * err * 11.0);
  EXPECT_NEAR(m.temperature[1], 2.0, 5 * err * 2.0);
  EXPECT_EQ(s.stats().collisions, 0u);
}

// Blocking mean and standard error of T_B / T_A over `sets` data sets of `steps` steps each.
measure::Blocking ratio_series(Solver& s, const std::vector<double>& mass, int sets, int steps,
                               bool scaled, std::vector<double>* a2_a = nullptr,
                               std::vector<double>* a2_b = nullptr) {
  std::vector<double> r;
  for (int k = 0; k < sets; ++k) {
    for (int i = 0; i < steps; ++i) {
      s.advance(1);
      if (scaled) s.rescale(std::sqrt(1.0 / s.temperature()));
    }
    const SpeciesMoments m = species_moments(s.velocities(), s.species(), mass);
    r.push_back(m.temperature[1] / m.temperature[0]);
    if (a2_a) a2_a->push_back(m.a2[0]);
    if (a2_b) a2_b->push_back(m.a2[1]);
  }
  return measure::blocking(r);
}

// The exact limit e = 1: masses 1 and 10 (sizes 1 and 1.4), the heavy species started 4x
// hotter, relax to T_heavy / T_light = 1. 300 data sets 2 tau apart after 60 tau: the ratio's
// standard error from blocking is ~0.2 %; 3 standard errors. A rule that ignored the masses
// (kick (1 + e)/2 for both) does not conserve energy per species and gives ~10.
TEST(DsmcMixture, ElasticMassesOneAndTenReachEquipartition) {
  DsmcMixture mx = binary(1.0, 1.0, 1.4, 10.0, 1.0, 2000, 2000);
  SolverParams p = mixture_params(mx, 0.01, 0.0, 0.1, 2);
  std::vector<Vec3> v = start(mx, 9);
  for (uint32_t i = 2000; i < 4000; ++i) v[i] = 2.0 * v[i];  // T_heavy = 4 T_light
  // tau: 1 / collision frequency at T = 2.5 (mean of 1 and 4); dt = 0.1 / omega there.
  const theory::MixtureState st = mixture_state(mx, 0.01);
  const std::vector<double> nu = theory::collision_frequencies(st, {2.5, 2.5});
  const double omega = 0.5 * (nu[0] + nu[1] + nu[2] + nu[3]);
  SolverParams q = p;
  q.dt = 0.1 / omega;
  Solver solver(q, v, species_labels(mx.counts));
  solver.advance(600);
  const measure::Blocking b = ratio_series(solver, {1.0, 10.0}, 300, 20, false);
  std::printf("elastic T_B/T_A = %.5f +- %.5f\n", b.mean, b.se);
  EXPECT_NEAR(b.mean, 1.0, 3 * b.se);
  EXPECT_LT(b.se, 0.005);
}

// T_B / T_A of a summary of a two-species run with x = 1/2, its standard error and the theory's.
// There T_A / T + T_B / T = 2 at every data set, so r = g / (2 - g) with g = T_B / T, and the
// blocking error of g carries to r as se_r = 2 se_g / (2 - g)^2.
struct Ratio {
  double value, se, theory;
};
Ratio heavy_to_light(const nlohmann::json& summary) {
  const auto& g = summary["species"][1]["temperature_ratio"];
  const double m = g["mean"].get<double>(), t = g["theory"].get<double>();
  return {m / (2 - m), 2 * g["se"].get<double>() / ((2 - m) * (2 - m)), t / (2 - t)};
}

// The theory's known accuracy for T_B / T_A at these parameters (x = 1/2, equal sizes,
// e >= 0.8, mass ratio <= 10): the Maxwellian approximation drops the species' a2_s. Our own
// long DSMC runs (docs/mixtures.md, check table) put it 0.4-0.8 % above the DSMC in free cooling
// and 0.4-1.3 % above it under heating; 2 % of the ratio is the bound used.
constexpr double kTheoryAccuracy = 0.02;

// Free cooling (scaled variables) at e = 0.8, masses 1 and 10, equal sizes: N = 4000 and 80
// data sets 5 tau apart give se_r ~ 0.007 (r = 2.05); the bound is 3 se_r + 2 % of r. A mass-
// blind collision rule or an unweighted T_s (m_s omitted) misses r by a factor of order 2 to 10.
TEST(DsmcMixture, FreeCoolingRatioMatchesGarzoDufty) {
  const Ratio r = heavy_to_light(testing::run_binary(0.8, 10.0, false, 4000, 80, 11));
  std::printf("cooling e = 0.8, m 1:10: T_B/T_A = %.4f +- %.4f, theory %.4f\n", r.value, r.se,
              r.theory);
  EXPECT_NEAR(r.value, r.theory, 3 * r.se + kTheoryAccuracy * r.theory);
  EXPECT_LT(r.se, 0.01);
}

// Heated by the equal random force at e = 0.8, masses 1 and 4: the balance
// (3/2) zeta_s T_s = 3 F / m_s (theory::heated_temperature_ratios) gives T_B/T_A = 0.936; the
// bound is as above (N = 3000, 60 data sets: se_r ~ 0.004). Noise heating all grains alike in
// velocity (not in momentum) would give the equipartition-breaking the other way, r ~ 3.
TEST(DsmcMixture, HeatedRatioMatchesTheEnergyBalance) {
  const Ratio r = heavy_to_light(testing::run_binary(0.8, 4.0, true, 3000, 60, 12));
  std::printf("heated e = 0.8, m 1:4: T_B/T_A = %.4f +- %.4f, theory %.4f\n", r.value, r.se,
              r.theory);
  EXPECT_NEAR(r.value, r.theory, 3 * r.se + kTheoryAccuracy * r.theory);
  EXPECT_LT(r.se, 0.01);
}

}  // namespace
}  // namespace grangas::dsmc

namespace grangas::dsmc {
namespace {

// `grangas dsmc` of a configuration with [[species]] (run_dsmc, as the CLI and a sweep's DSMC
// points call it): the species, counts and pair restitution reach the solver, summary.json has
// the species block beside the theory, and a mixture the DSMC cannot run (the Maxwell kernel)
// is refused before anything is written.
TEST(DsmcMixture, RunTakesTheConfigsSpecies) {
  const std::string text =
      "[system]\nn_particles = 2000\nrestitution = 0.9\nvolume_fraction = 0.01\n"
      "[run]\nequilibration = 10\ndata_sets = 8\ndata_set_interval = 5\n"
      "[dsmc]\ntime_step = 0.1\n"
      "[[species]]\nname = \"light\"\nfraction = 0.5\n"
      "[[species]]\nname = \"heavy\"\nmass = 10.0\nfraction = 0.5\n"
      "[[restitution_pairs]]\nspecies = [\"heavy\", \"heavy\"]\nrestitution = 0.7\n";
  const Config c = parse_config(text);
  const DsmcMixture mx = mixture_of(c);
  ASSERT_EQ(mx.size(), 2u);
  EXPECT_EQ(mx.restitution, (std::vector<double>{0.9, 0.9, 0.9, 0.7}));
  const std::filesystem::path dir = testing_util::fresh_dir("dsmc_mixture_run");
  DsmcRunOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  ASSERT_EQ(run_dsmc(c, o), 0);
  std::ifstream in(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["species"].size(), 2u);
  EXPECT_EQ(j["species"][1]["name"], "heavy");
  EXPECT_EQ(j["species"][1]["count"], 1000);
  EXPECT_EQ(j["species"][1]["mass"], 10.0);
  theory::MixtureState st = mixture_state(mx, c.system.volume_fraction);
  EXPECT_DOUBLE_EQ(j["species"][1]["temperature_ratio"]["theory"].get<double>(),
                   theory::heated_temperature_ratios(st)[1]);
  // The heavy species is colder under the equal random force: 8 data sets of 2000 grains put
  // its T_s/T within a few per cent (theory 0.93).
  EXPECT_LT(j["species"][1]["temperature_ratio"]["mean"].get<double>(), 0.99);
  EXPECT_TRUE(j["theory"]["chi"].is_array());
  std::filesystem::remove_all(dir);
  // The Maxwell kernel takes one species: refused, nothing written.
  Config m = c;
  m.dsmc.kernel = "maxwell";
  const std::filesystem::path bad = testing_util::fresh_dir("dsmc_mixture_bad");
  o.out_dir = bad.string();
  EXPECT_THROW(run_dsmc(m, o), InputError);
  EXPECT_FALSE(std::filesystem::exists(bad / "config.toml"));
  std::filesystem::remove_all(bad);
}

}  // namespace
}  // namespace grangas::dsmc
