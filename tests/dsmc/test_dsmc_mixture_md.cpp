// tests/dsmc/test_dsmc_mixture_md.cpp — (label long) MD against the DSMC of the same heated
// binary mixture at nu = 1 %: the temperature ratio T_B / T_A and each species' a2_s, each as
// z = (MD - DSMC) / sqrt(se_MD^2 + se_DSMC^2); prints the MD-DSMC table of docs/mixtures.md.
// Bound: |z| <= 3 for each of the 12 comparisons (2 for each would fail a correct code with
// probability 1 - 0.954^12 = 43 %; 3 with 3.2 %) and sum z^2 <= 26.2, the 99th percentile of
// chi^2 with 12 degrees of freedom. About 10 CPU-min:
//   cd build && ctest -L long -R DsmcMixtureMd --output-on-failure
// The MD runs the engine directly (x = 1/2, equal sizes 1, masses 1 and m, N = 2000, the
// paper's pairwise kicks of all N particles every 0.05 collision times, F from the theory's
// balance at T = 1); the DSMC is dsmc_mixture_runs.hpp's run at the same e, m and nu.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "dsmc/dsmc_mixture_runs.hpp"
#include "dsmc/mixture.hpp"
#include "engine/engine.hpp"
#include "engine/initial_state.hpp"
#include "measure/blocking.hpp"
#include "theory/mixture.hpp"

namespace grangas::dsmc {
namespace {

struct Measured {
  measure::Blocking ratio, a2_a, a2_b;
};

// The heated MD of the binary mixture: `sets` data sets 5 tau apart after 50 tau.
Measured run_md(double e, double mass_ratio, uint32_t n, int sets, uint64_t seed) {
  const double nu = 0.01;
  const DsmcMixture mx = testing::binary(1.0, 1.0, 1.0, mass_ratio, e, n / 2, n - n / 2);
  const theory::MixtureState st = mixture_state(mx, nu);
  const std::vector<double> g = theory::heated_temperature_ratios(st);
  const std::vector<double> f = theory::collision_frequencies(st, g);
  const double omega = 0.5 * (f[0] + f[1] + f[2] + f[3]), tau = 1 / omega;
  EngineParams p;
  p.box_length = std::cbrt(n * M_PI / 6 / nu);
  p.restitution = e;
  p.mixture.species = {{1.0, 1.0}, {1.0, mass_ratio}};
  p.forcing = WhiteNoiseParams{theory::heated_strength(st, 1.0), 0.05 * tau, n & ~1u, seed};
  p.reorder_interval = 2 * tau;
  p.threads = 2;
  // Species alternate in id order; positions on the lattice, one Maxwellian T = 1.
  std::vector<uint8_t> species(n);
  std::vector<double> mass(n);
  for (uint32_t k = 0; k < n; ++k) {
    species[k] = uint8_t(k % 2);
    mass[k] = k % 2 ? mass_ratio : 1.0;
  }
  Engine eng(p, lattice_positions(n, p.box_length, 1.0), maxwellian_velocities(n, 1.0, seed, mass),
             0, 0, species);
  // Data sets half-way between two kicks: a grain's T_s jumps by 2 F dtbar / m_s at a kick
  // and decays by zeta_s T_s dtbar until the next, so T_B / T_A just before a kick exceeds the
  // one just after by dtbar (zeta_A - zeta_B) T_B / T_A (0.5 % at e = 0.8, m = 4); half-way is the
  // cycle's mean to second order in dtbar, as the DSMC's symmetric (Strang) point is.
  const double half = 0.5 * p.forcing->interval;
  eng.advance_to(50 * tau + half);
  std::vector<double> r, a, b;
  for (int k = 1; k <= sets; ++k) {
    eng.advance_to((50 + 5.0 * k) * tau + half);
    const Snapshot s = eng.snapshot();
    std::vector<uint8_t> sp(s.id.size());
    for (size_t i = 0; i < s.id.size(); ++i) sp[i] = uint8_t(eng.species_of(s.id[i]));
    const SpeciesMoments m = species_moments(s.vel, sp, {1.0, mass_ratio});
    r.push_back(m.temperature[1] / m.temperature[0]);
    a.push_back(m.a2[0]);
    b.push_back(m.a2[1]);
  }
  return {measure::blocking(r), measure::blocking(a), measure::blocking(b)};
}

TEST(DsmcMixtureMd, HeatedMdAgreesWithDsmc) {
  double chi2 = 0;
  for (const double e : {0.9, 0.8})
    for (const double mr : {4.0, 10.0}) {
      const Measured md = run_md(e, mr, 2000, 400, 5);
      const nlohmann::json d = testing::run_binary(e, mr, true, 10000, 200, 3);
      const auto& gb = d["species"][1]["temperature_ratio"];
      const double gm = gb["mean"].get<double>(), t = gb["theory"].get<double>();
      const double dr = gm / (2 - gm), dse = 2 * gb["se"].get<double>() / ((2 - gm) * (2 - gm));
      const double da = d["species"][0]["a2"]["mean"].get<double>(),
                   dsa = d["species"][0]["a2"]["se"].get<double>();
      const double db = d["species"][1]["a2"]["mean"].get<double>(),
                   dsb = d["species"][1]["a2"]["se"].get<double>();
      std::printf(
          "| %.1f | %.0f | %.4f ± %.4f | %.4f ± %.4f | %.4f | %.4f ± %.4f | %.4f ± %.4f | "
          "%.4f ± %.4f | %.4f ± %.4f |\n",
          e, mr, md.ratio.mean, md.ratio.se, dr, dse, t / (2 - t), md.a2_a.mean, md.a2_a.se, da,
          dsa, md.a2_b.mean, md.a2_b.se, db, dsb);
      std::fflush(stdout);
      for (const double z : {(md.ratio.mean - dr) / std::hypot(md.ratio.se, dse),
                             (md.a2_a.mean - da) / std::hypot(md.a2_a.se, dsa),
                             (md.a2_b.mean - db) / std::hypot(md.a2_b.se, dsb)}) {
        EXPECT_LE(std::abs(z), 3.0) << "e " << e << ", m " << mr;
        chi2 += z * z;
      }
      EXPECT_LT(md.ratio.se, 0.01);
    }
  std::printf("sum z^2 = %.2f over 12 comparisons\n", chi2);
  EXPECT_LE(chi2, 26.2);
}

}  // namespace
}  // namespace grangas::dsmc
