// run/cooling_state.cpp — a cooling replica's samples <-> bytes (see cooling_state.hpp).
#include "run/cooling_state.hpp"

#include <array>

#include "core/byte_codec.hpp"

namespace grangas {

namespace {

// The doubles of a sample, in their stored order.
template <class P>
auto doubles(P& p) {
  return std::array{&p.time,
                    &p.collisions,
                    &p.collision_frequency,
                    &p.mean_temperature,
                    &p.haff_temperature,
                    &p.ke_integral,
                    &p.obs.temperature,
                    &p.obs.a2,
                    &p.obs.a3,
                    &p.obs.shear_temperature,
                    &p.obs.longitudinal_temperature,
                    &p.obs.density_mode,
                    &p.obs.density_contrast};
}
constexpr size_t kPointBytes = 13 * 8 + 2 * 8 + 4;

}  // namespace

std::string encode_cooling_progress(const CoolingProgress& p) {
  codec::Writer w;
  w.f64(p.t_start);
  w.u64(p.pts.size());
  for (CoolingPoint q : p.pts) {
    for (double* v : doubles(q)) w.f64(*v);
    w.u64(q.guarded);
    w.u64(q.total_collisions);
    w.i32(q.obs.coarse_cells);
  }
  return std::move(w.bytes());
}

CoolingProgress decode_cooling_progress(std::string_view bytes, size_t max_points) {
  codec::Reader r(bytes);
  CoolingProgress p;
  p.t_start = r.f64("cooling start temperature");
  p.pts.resize(r.count("cooling samples", kPointBytes, max_points));
  for (CoolingPoint& q : p.pts) {
    for (double* v : doubles(q)) *v = r.f64("cooling sample");
    q.guarded = r.u64("cooling sample");
    q.total_collisions = r.u64("cooling sample");
    q.obs.coarse_cells = r.i32("cooling sample");
  }
  if (r.left() != 0) throw codec::DecodeError("cooling samples: bytes after the last field");
  return p;
}

}  // namespace grangas
