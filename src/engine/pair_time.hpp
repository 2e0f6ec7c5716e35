// engine/pair_time.hpp — (private) the collision-time kernel shared by the engine's files.
#pragma once
#include <cmath>

#include "engine/event_tree.hpp"
#include "engine/particle.hpp"

namespace grangas::detail {

// Absolute time >= t at which spheres a and b (b displaced by the periodic `shift`) touch,
// or kNever if they do not before `horizon`, at contact distance sigma_ab = sqrt(sigma2): 1 on
// the monodisperse path (a literal, so that path compiles to the code it always had), the
// pair's table entry on the species path.
// Written so that the common outcome (receding, or too far to meet before the horizon) is
// decided by one well-predicted branch; the result is that of the plain sequence of tests
// (receding -> never; touching -> see below; gap > -2 bb (horizon - t) -> never; miss -> never).
// Touching (gap <= 0, an overlap left by round-off) and approaching: along the relative path
// |dr + dv s|^2 - sigma2 = gap + 2 bb s + dv2 s^2 the overlap deepens by at most bb^2 / dv2 beyond
// the -gap it already has. If that is smaller than -gap, the stored positions cannot tell a
// contact from a graze (a pair sliding apart at g_n ~ sqrt(-gap) |dv| ~ 1e-8 sqrt(T)): let
// it pass, as codes that place such a contact in the past do. Colliding it "now" instead fed
// inelastic-collapse chains down to the guard speed: 3 % of all collisions at e = 0.1,
// nu = 21.4 %, against 0.08 % (docs/collapse.md).
[[gnu::always_inline]] inline double pair_time(const Particle& a, const Particle& b,
                                               const Vec3& shift, double t, double horizon,
                                               double sigma2 = 1.0) {
  const Vec3 dr = (b.r + shift + (t - b.t) * b.v) - (a.r + (t - a.t) * a.v);
  const Vec3 dv = b.v - a.v;
  const double bb = dot(dr, dv);
  const double gap = norm2(dr) - sigma2;
  // t_c >= gap / (-2 bb): prune without a square root what cannot happen before the horizon.
  // (With bb < 0 and horizon >= t, a touching pair, gap <= 0, always passes.)
  if (__builtin_expect((bb < 0) & (gap <= -2.0 * bb * (horizon - t)), 0)) {
    const double dv2 = norm2(dv);
    if (gap <= 0) return bb * bb > -gap * dv2 ? t : EventTree::kNever;  // see above

    const double disc = bb * bb - dv2 * gap;
    if (disc < 0) return EventTree::kNever;               // miss
    const double tc = t + gap / (-bb + std::sqrt(disc));  // stable root of the quadratic
    return tc < horizon ? tc : EventTree::kNever;
  }
  return EventTree::kNever;  // receding, or not before the horizon
}

}  // namespace grangas::detail
