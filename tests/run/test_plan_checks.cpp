// tests/run/test_plan_checks.cpp — the one validation of a run (run/plan_checks.hpp): what
// cannot hold or cannot be computed is refused by name with a non-empty range, and the memory
// model agrees with what the engine allocates.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "engine/engine.hpp"
#include "engine/initial_state.hpp"
#include "io/config.hpp"
#include "run/memory_estimate.hpp"
#include "run/plan.hpp"
#include "run/plan_checks.hpp"

namespace grangas {
namespace {

// The message of the InputError that `f` throws ("" if none).
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

std::string plan_refusal(const std::vector<std::string>& sets) {
  return refusal([&] { make_plan(parse_config("", sets)); });
}

RunCheckOptions no_memory() {
  RunCheckOptions o;
  o.memory = false;
  return o;
}

std::string run_refusal(const std::vector<std::string>& sets) {
  return refusal([&] { validate_run(parse_config("", sets), no_memory()); });
}

// Every "[lo, hi]" in the message must have lo <= hi, and there must be one.
void expect_non_empty_ranges(const std::string& msg) {
  const std::regex range(R"(\[([-+0-9.e]+), ([-+0-9.e]+)\])");
  int found = 0;
  for (auto it = std::sregex_iterator(msg.begin(), msg.end(), range); it != std::sregex_iterator();
       ++it, ++found) {
    EXPECT_LE(std::stod((*it)[1]), std::stod((*it)[2])) << msg;
  }
  EXPECT_GT(found, 0) << "no range in: " << msg;
}

TEST(PlanChecks, TheRunLengthNamesTheKeyThatWasSetWithANonEmptyRange) {
  // N = 4000: the clock resolves 2^52 1e-4 / 4000 = 1.126e8 mean collision times.
  const std::string sets = plan_refusal({"run.data_sets=1e15"});
  EXPECT_NE(sets.find("run.data_sets in [2, 11258994]"), std::string::npos) << sets;
  expect_non_empty_ranges(sets);
  const std::string eq = plan_refusal({"run.equilibration=1e30"});
  EXPECT_NE(eq.find("run.equilibration in [0, 1.12589e+08]"), std::string::npos) << eq;
  expect_non_empty_ranges(eq);
  const std::string dt = plan_refusal({"run.data_set_interval=1e20"});
  EXPECT_NE(dt.find("run.data_set_interval in [5, 2.2518"), std::string::npos) << dt;
  expect_non_empty_ranges(dt);
  // All three too large: each range with the other two at their minimum.
  const std::string all =
      plan_refusal({"run.data_set_interval=1e20", "run.data_sets=1e15", "run.equilibration=1e30"});
  EXPECT_NE(all.find("at their minimum"), std::string::npos) << all;
  expect_non_empty_ranges(all);
  EXPECT_EQ(plan_refusal({"run.data_sets=1000000", "run.data_set_interval=100"}), "");
}

TEST(PlanChecks, StrengthTemperatureAndDilutionHaveTheirRanges) {
  const std::string f = plan_refusal({"forcing.strength=1e300"});
  EXPECT_EQ(f.rfind("forcing.strength = 1e+300 is outside the allowed range [", 0), 0u) << f;
  expect_non_empty_ranges(f);
  // F ~ T^3/2: the range is F(T = 1e-100) .. F(T = 1e100), F(1) ~ 0.2 at e = 0.5, nu = 0.214.
  EXPECT_EQ(plan_refusal({"forcing.strength=1e140"}), "");
  EXPECT_NE(plan_refusal({"forcing.strength=1e-160"}), "");
  for (const char* t : {"forcing.temperature=1e-300", "forcing.temperature=1e300"}) {
    const std::string m = refusal([&] { parse_config("", {t}); });
    EXPECT_EQ(m.rfind("forcing.temperature = ", 0), 0u) << m;
    expect_non_empty_ranges(m);
  }
  EXPECT_EQ(plan_refusal({"forcing.temperature=1e-100"}), "");
  EXPECT_EQ(plan_refusal({"forcing.temperature=1e100"}), "");
  const std::string nu = plan_refusal({"system.volume_fraction=1e-300"});
  EXPECT_EQ(
      nu.rfind("system.volume_fraction = 1e-300 is outside the allowed range [1e-07, 0.49]", 0), 0u)
      << nu;
  EXPECT_EQ(plan_refusal({"system.volume_fraction=2e-7", "system.n_particles=100"}), "");
}

TEST(PlanChecks, TheSteadyProtocolNeedsABalance) {
  // No forcing at e < 1: the gas cools (T fell 30 % while summary.json said steady).
  const std::string none = run_refusal({"forcing.kind=none"});
  EXPECT_NE(none.find("forcing.kind = \"none\""), std::string::npos) << none;
  EXPECT_NE(none.find("run.protocol = \"cooling\""), std::string::npos) << none;
  EXPECT_NE(run_refusal({"forcing.strength=0"}).find("forcing.strength = 0"), std::string::npos);
  // Heating an elastic gas: T grows for ever.
  EXPECT_NE(run_refusal({"system.restitution=1", "forcing.strength=0.5"})
                .find("forcing.strength = 0.5 > 0 with system.restitution = 1"),
            std::string::npos);
  // What can hold: free cooling, an elastic gas without forcing, the heated default.
  EXPECT_EQ(run_refusal({"forcing.kind=none", "run.protocol=cooling"}), "");
  EXPECT_EQ(run_refusal({"forcing.kind=none", "system.restitution=1"}), "");
  EXPECT_EQ(run_refusal({"system.restitution=1"}), "");
  EXPECT_EQ(run_refusal({}), "");
  // An engine may still cool freely (Python's Engine without noise): make_plan accepts it.
  EXPECT_EQ(plan_refusal({"forcing.kind=none"}), "");
}

TEST(PlanChecks, AdvanceTargetsMustBeFiniteAndResolved) {
  EXPECT_NE(refusal([] { check_advance_target(0, std::nan(""), 1, 1000); }), "");
  EXPECT_NE(refusal([] { check_advance_target(0, INFINITY, 1, 1000); }), "");
  EXPECT_NE(refusal([] { check_advance_target(2, 1, 1, 1000); }), "");
  // 2^52 1e-4 / 1000 = 4.5e8 collision times of 0.5.
  EXPECT_EQ(refusal([] { check_advance_target(0, 2e8, 0.5, 1000); }), "");
  const std::string m = refusal([] { check_advance_target(0, 3e8, 0.5, 1000); });
  EXPECT_NE(m.find("Engine.advance_to(t = 300000000)"), std::string::npos) << m;
  expect_non_empty_ranges(m);
}

// The model's engine bytes against Engine::bytes() of a real engine, heated (global kicks, 1
// and 2 threads) and elastic, after a short run (so the kick and batch scratch exists). The
// model's constants are the measured per-particle sizes rounded up: it may exceed the engine
// by its rounding (a few %), never fall below it, and a model off by 10 % fails (measured: 2.7-3.4
// % over).
TEST(PlanChecks, MemoryModelMatchesTheEngine) {
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"system.n_particles=20000"},
        std::vector<std::string>{"system.n_particles=20000", "engine.threads=2"},
        std::vector<std::string>{"system.n_particles=20000", "system.restitution=1"}}) {
    const Config c = parse_config("", sets);
    const RunPlan p = make_plan(c);
    EngineParams ep = engine_params(p, c);
    ep.threads = unsigned(std::max(1, c.engine.threads));
    Engine e(ep, lattice_positions(p.n, p.box_length),
             maxwellian_velocities(p.n, p.temperature, 1));
    e.advance_to(0.5 * p.collision_time);
    const double have = double(e.bytes()), model = estimate_engine_bytes(p, ep.threads);
    std::printf("%s: engine %.1f, model %.1f bytes per particle\n", sets.back().c_str(), have / p.n,
                model / p.n);
    EXPECT_GE(model, have) << sets.back();
    EXPECT_LE(model, 1.1 * have) << sets.back();
  }
}

TEST(PlanChecks, MemoryEstimateCountsTheFftGridAndTheReplicas) {
  // L = 3742 at N = 1e8, nu = 0.001: spacing 0.05 asks for G >= 74,840, 4 bytes x G^3 > 1e15.
  const Config big = parse_config("", {"system.n_particles=100000000",
                                       "system.volume_fraction=0.001", "measure.fft_spacing=0.05"});
  const MemoryEstimate m = estimate_memory(big, make_plan(big), 1, 1);
  EXPECT_GT(m.fft_grid, 1e15);
  EXPECT_GT(m.engine, 1e8 * 136);
  const std::string why = refusal([&] {
    RunCheckOptions o;
    validate_run(big, o);
  });
  EXPECT_NE(why.find("the run needs about"), std::string::npos) << why;
  EXPECT_NE(why.find("this machine has"), std::string::npos) << why;
  // Replicas at once add up; without correlations there is no grid.
  const Config small = parse_config("", {"measure.correlations=false", "run.replicas=4"});
  const MemoryEstimate one = estimate_memory(small, make_plan(small), 1, 1);
  const MemoryEstimate four = estimate_memory(small, make_plan(small), 4, 1);
  EXPECT_EQ(one.fft_grid, 0);
  EXPECT_DOUBLE_EQ(four.total - one.total, 3 * one.replica);
  EXPECT_GT(machine_memory().available, 0);  // /proc/meminfo on Linux
}

}  // namespace
}  // namespace grangas
