// tests/dsmc/test_dsmc_unit.cpp — the parts of the DSMC one by one (its normal variates:
// tests/core/test_ziggurat.cpp): impact
// directions, one collision step (momentum, energy, rate), the white-noise step (momentum,
// heating 2F), reproducibility across threads, the Enskog collision frequency and the energy
// balance, and the `grangas dsmc` outputs (summary keys shared with the MD, results.h5).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "dsmc/collide.hpp"
#include "dsmc/dsmc_stats.hpp"
#include "dsmc/run_dsmc.hpp"
#include "dsmc/simulate.hpp"
#include "dsmc/solver.hpp"
#include "engine/initial_state.hpp"
#include "theory/enskog.hpp"
#include "theory/sonine_theory.hpp"
#include "util/test_util.hpp"  // fresh_dir: a directory of this process

namespace grangas::dsmc {
namespace {

TEST(DsmcUnit, LambertDirectionHasCosineDensity) {
  RandomStream rng(3, Stream::Test, 1, 0);
  const Vec3 ghat = (1.0 / std::sqrt(3.0)) * Vec3{1, -1, 1};
  double c1 = 0, c2 = 0;
  constexpr int kN = 200'000;
  for (int i = 0; i < kN; ++i) {
    const Vec3 s = lambert_direction(ghat, rng);
    ASSERT_NEAR(norm(s), 1.0, 1e-12);
    const double c = dot(s, ghat);
    ASSERT_GE(c, 0.0);
    c1 += c;
    c2 += c * c;
  }
  EXPECT_NEAR(c1 / kN, 2.0 / 3.0, 3e-3);  // density 2x on [0, 1]: <x> = 2/3, <x^2> = 1/2
  EXPECT_NEAR(c2 / kN, 0.5, 3e-3);
}

TEST(DsmcUnit, CollisionStepConservesMomentumAndCountsItsLoss) {
  for (Kernel k : {Kernel::HardSpheres, Kernel::Maxwell}) {
    std::vector<Vec3> v = maxwellian_velocities(5000, 1.0, 11);
    double ke0 = 0;
    Vec3 p0{0, 0, 0};
    for (const Vec3& u : v) ke0 += 0.5 * norm2(u), p0 += u;
    CollisionStep step{k, 0.7, 0.3, 4.0 / std::sqrt(std::numbers::pi), 0.5};
    RandomStream rng(1, Stream::Dsmc, 0, 0);
    const CollisionCounts c = collide_group(step, Group{v.data(), 5000, 1234, 5000}, rng);
    double ke1 = 0;
    Vec3 p1{0, 0, 0};
    for (const Vec3& u : v) ke1 += 0.5 * norm2(u), p1 += u;
    EXPECT_NEAR(norm(p1 - p0), 0.0, 1e-10);
    EXPECT_NEAR(ke0 - ke1, c.dissipated, 1e-9 * ke0);
    // Expected collisions (N/2) n chi pi <|g|> dt with <|g|> = 4 sqrt(T/pi), T = 1.
    const double expected = 0.5 * 5000 * 0.3 * 4.0 / std::sqrt(std::numbers::pi) * 0.5;
    EXPECT_NEAR(double(c.collisions), expected, 5.0 * std::sqrt(expected));
    if (k == Kernel::Maxwell) {
      EXPECT_EQ(c.collisions, c.candidates);
    }
  }
}

TEST(DsmcUnit, NoiseHeatsAt2FAndKeepsMomentum) {
  SolverParams p;
  p.strength = 0.25;
  p.dt = 0.01;
  p.group_size = 1000;  // several groups
  p.threads = 2;
  Solver s(p, maxwellian_velocities(20000, 1.0, 5));
  s.advance(100);  // t = 1: T = 1 + 2F t = 1.5 in the mean
  EXPECT_NEAR(s.temperature(), 1.5, 0.02);
  EXPECT_NEAR(norm(s.momentum()), 0.0, 1e-9);
  EXPECT_NEAR(s.stats().injected_energy / (1.5 * 20000), 2.0 * 0.25 * 1.0, 0.02);
  EXPECT_EQ(s.stats().collisions, 0u);
}

TEST(DsmcUnit, ThreadsDoNotChangeTheResult) {
  Config c = testing::state_config(0.8, 3000, 0.1, "hard_spheres", 9);
  c.dsmc.group_size = 700;
  c.dsmc.threads = 1;
  Solver a = testing::make_solver(c);
  c.dsmc.threads = 3;
  Solver b = testing::make_solver(c);
  a.advance(50);
  b.advance(50);
  ASSERT_EQ(a.velocities().size(), b.velocities().size());
  for (std::size_t i = 0; i < a.velocities().size(); ++i) {
    ASSERT_EQ(a.velocities()[i].x, b.velocities()[i].x) << i;
    ASSERT_EQ(a.velocities()[i].z, b.velocities()[i].z) << i;
  }
  EXPECT_EQ(a.stats().collisions, b.stats().collisions);
}

TEST(DsmcUnit, CollisionFrequencyAndEnergyBalanceMatchEnskog) {
  for (const char* kernel : {"hard_spheres", "maxwell"}) {
    Config c = testing::state_config(0.7, 20000, 0.2, kernel, 2);
    c.run.equilibration = 10;
    c.run.data_sets = 4;
    c.run.data_set_interval = 5;
    const DsmcResult r = simulate_dsmc(c);
    const nlohmann::json& j = r.summary;
    const double omega = j["collision_frequency"]["mean"];
    const double enskog = j["collision_frequency"]["enskog"];
    EXPECT_NEAR(omega / enskog, 1.0, 0.01) << kernel;  // s.e. ~0.1 %
    const double in = j["energy_balance"]["injected_rate"];
    const double out = j["energy_balance"]["dissipated_rate"];
    EXPECT_NEAR(in / out, 1.0, 0.03) << kernel;
    EXPECT_NEAR(j["temperature"]["mean"].get<double>(), 1.0, 0.02) << kernel;
    EXPECT_LT(j["momentum_max_abs"].get<double>(), 1e-8);
  }
}

TEST(DsmcUnit, RunWritesTheMdOutputs) {
  const std::string dir = testing_util::fresh_dir("dsmc_run").string();
  Config c =
      parse_config("", {"system.n_particles=2000", "system.restitution=0.5", "run.equilibration=5",
                        "run.data_sets=3", "run.data_set_interval=5", "dsmc.time_step=0.2"});
  DsmcRunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  ASSERT_EQ(run_dsmc(c, o), 0);
  for (const char* f : {"config.toml", "summary.json", "results.h5", "run.log"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / f)) << f;
  std::ifstream in(std::filesystem::path(dir) / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["method"], "dsmc");
  EXPECT_EQ(j["samples"], 3);
  for (const char* k : {"a1", "a2", "a3", "a4", "a5"}) EXPECT_TRUE(j["sonine"].contains(k)) << k;
  EXPECT_TRUE(j["sonine_recursion"]["a2"]["mean"].is_number());
  EXPECT_TRUE(j.contains("tail"));
  EXPECT_FALSE(j["correlation"]["enabled"].get<bool>());
  EXPECT_TRUE(j["a1_check"]["ok"].get<bool>());
  EXPECT_DOUBLE_EQ(j["theory"]["a2_hs"].get<double>(), theory::a2_hs(3, 0.5));
  EXPECT_TRUE(j["theory"]["a2_two_term"].is_number());
  EXPECT_EQ(j["dsmc"]["kernel"], "hard_spheres");
  // Error bars as the MD's (measure/blocking): every entry has se, tau_int and the flags; with
  // M = 3 < 8 data sets no blocking level can confirm a plateau, so each entry is unconverged
  // and warned about in summary.json, run.log and the console text.
  for (const nlohmann::json* e : {&j["temperature"], &j["temperature"]["snapshot"],
                                  &j["collision_frequency"], &j["sonine"]["a2"]}) {
    for (const char* k : {"mean", "std", "se", "se_err", "tau_int", "correlated", "converged"})
      EXPECT_TRUE(e->contains(k)) << k;
    EXPECT_FALSE((*e)["converged"].get<bool>());
  }
  EXPECT_EQ(j["dsmc"]["sonine_standard_error"]["a2"], j["sonine"]["a2"]["se"]);
  std::ifstream log_in(std::filesystem::path(dir) / "run.log");
  const std::string log((std::istreambuf_iterator<char>(log_in)), {});
  for (const char* name : {"temperature", "collision_frequency", "sonine.a2"}) {
    const std::string w =
        "warning: " + std::string(name) + ": the blocking analysis found no plateau";
    bool listed = false;
    for (const auto& x : j["warnings"]) listed |= x.get<std::string>().rfind(w, 0) == 0;
    EXPECT_TRUE(listed) << name;
    EXPECT_NE(log.find(w), std::string::npos) << name;
  }
  const std::string text = dsmc_summary_text(j);
  EXPECT_NE(text.find("(se; std"), std::string::npos) << text;
  EXPECT_NE(text.find("warning: sonine.a2:"), std::string::npos) << text;
  EXPECT_EQ(parse_config([&] {
              std::ifstream t(std::filesystem::path(dir) / "config.toml");
              return std::string(std::istreambuf_iterator<char>(t), {});
            }()),
            c);
  std::filesystem::remove_all(dir);
}

TEST(DsmcUnit, ElasticGasWithoutForcingKeepsItsEnergy) {
  Config c = parse_config("", {"system.n_particles=4000", "system.restitution=1",
                               "forcing.kind=none", "dsmc.time_step=0.2"});
  Solver s = testing::make_solver(c);
  const double ke0 = s.kinetic_energy();
  s.advance(100);
  EXPECT_NEAR(s.kinetic_energy(), ke0, 1e-9 * ke0);
  // (N/2) collisions per mean collision time: 2000 x 100 x 0.2.
  EXPECT_NEAR(double(s.stats().collisions), 40000.0, 1000.0);
}

}  // namespace
}  // namespace grangas::dsmc
