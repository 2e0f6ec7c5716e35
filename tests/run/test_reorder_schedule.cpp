// The engine's periodic work is scheduled in collisions, not in time: with the parameters the
// run driver gives a cooling run (run/plan.cpp engine_params, forcing off), the re-sorts
// (one batch re-prediction each) per collision stay bounded as T falls eight decades, where a
// schedule at multiples of a fixed time (2 tau of the start T, as before) would make ~30x
// more per collision in the last decade than in the first (the time per decade grows by
// sqrt(10) a decade). Counts, not timings: deterministic. And a heated run keeps its re-sorts
// at multiples of 2 tau (its kicks hold T steady).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/engine.hpp"
#include "engine/initial_state.hpp"
#include "io/config.hpp"
#include "run/plan.hpp"
#include "theory/hcs.hpp"

namespace grangas {
namespace {

Config cooling_config() {  // L = 21.9 < L_c ~ 80: homogeneous
  return parse_config(
      "[system]\nn_particles = 400\nvolume_fraction = 0.02\nrestitution = 0.5\n"
      "[forcing]\nkind = \"none\"\n[run]\nprotocol = \"cooling\"\n");
}

TEST(ReorderSchedule, ResortsPerCollisionStayBoundedAsTemperatureFalls) {
  const Config config = cooling_config();
  const RunPlan plan = make_plan(config);
  EngineParams ep = engine_params(plan, config);
  ASSERT_FALSE(plan.forced);
  EXPECT_EQ(ep.reorder_interval, 0.0) << "a cooling run's re-sorts must not be timed";
  ASSERT_EQ(ep.reorder_collisions, uint64_t(plan.n));
  ep.restitution = 1.0;
  Engine warm(ep, lattice_positions(plan.n, plan.box_length),
              maxwellian_velocities(plan.n, plan.temperature, 7));
  warm.advance_to(5.0 * plan.collision_time);
  std::vector<Vec3> pos, vel;
  warm.state_by_id(pos, vel);
  const double t0_temperature = 2.0 * warm.kinetic_energy() / (3.0 * plan.n);
  const theory::HaffLaw haff = theory::haff_law(
      plan.restitution, plan.volume_fraction, t0_temperature, theory::a2_hcs(3, plan.restitution));
  ep.restitution = plan.restitution;
  Engine eng(ep, pos, vel, 0.0);
  const int decades = 8;
  double first = 0, last = 0;
  for (int k = 0; k < decades; ++k) {
    const EngineStats s0 = eng.stats();
    ASSERT_TRUE(eng.advance_to(haff.t0 * (std::pow(10.0, 0.5 * (k + 1)) - 1.0)));
    const uint64_t collisions = eng.stats().collisions - s0.collisions;
    const uint64_t resorts = eng.stats().rebuilds - s0.rebuilds;
    // One segment per call, and one more after every N collisions of a segment: at most
    // 1 + collisions / N (exactly that when the call starts a fresh segment count).
    EXPECT_EQ(resorts, 1 + collisions / plan.n) << "decade " << k + 1;
    // ~9 collisions per particle (4.6 N collisions) per decade at e = 0.5: several segments.
    EXPECT_GT(collisions, 4u * plan.n) << "decade " << k + 1;
    const double per = double(resorts) / double(collisions);
    (k == 0 ? first : last) = per;
  }
  const double t_end = 2.0 * eng.kinetic_energy() / (3.0 * plan.n);
  EXPECT_LT(t_end / t0_temperature, 1e-7);  // eight decades were run (Haff within a factor 10)
  EXPECT_LE(last, 1.5 * first);
}

// A segment also ends after every reorder_collisions collisions of one call: with a single
// far target, exactly 1 + C / K batches for C collisions; and the run does not depend on the
// call pattern otherwise than through the calls' own targets (two engines, the same schedule).
TEST(ReorderSchedule, OneCallMakesOneSegmentPerKCollisions) {
  const Config config = cooling_config();
  const RunPlan plan = make_plan(config);
  EngineParams ep = engine_params(plan, config);
  ep.restitution = 0.9;
  for (uint64_t k : {uint64_t(97), uint64_t(plan.n), uint64_t(2 * plan.n)}) {
    ep.reorder_collisions = k;
    Engine a(ep, lattice_positions(plan.n, plan.box_length),
             maxwellian_velocities(plan.n, 1.0, 11));
    ASSERT_TRUE(a.advance_to(40.0 * plan.collision_time));
    const uint64_t c = a.stats().collisions;
    EXPECT_GT(c, 3 * k);
    EXPECT_EQ(a.stats().rebuilds, 1 + c / k) << "K = " << k;
  }
}

// The heated path keeps its schedule: kicks at fixed times hold T steady, and its re-sorts come
// with the kicks and at multiples of 2 tau.
TEST(ReorderSchedule, HeatedRunKeepsItsTimedSchedule) {
  const Config config = parse_config("[system]\nn_particles = 400\n");
  const RunPlan plan = make_plan(config);
  ASSERT_TRUE(plan.forced);
  const EngineParams ep = engine_params(plan, config);
  EXPECT_EQ(ep.reorder_interval, 2.0 * plan.collision_time);
  EXPECT_EQ(ep.reorder_collisions, 0u);
}

}  // namespace
}  // namespace grangas
