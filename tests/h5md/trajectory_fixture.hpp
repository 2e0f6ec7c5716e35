// tests/h5md/trajectory_fixture.hpp — synthetic frames for the trajectory tests: uniform
// positions in [0, L) that do not overlap, Maxwellian velocities and ids in a shuffled order (as
// the engine keeps its arrays in spatial, not id, order). Fixed seeds (Stream::Test).
#pragma once
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/random.hpp"
#include "core/snapshot.hpp"
#include "io/snapshot_order.hpp"
#include "measure/synthetic.hpp"

namespace grangas::test {

// n uniform positions in [0, L) with no two closer than sigma = 1 (random sequential addition,
// O(n^2): the frames `grangas analyze` accepts are states of hard spheres).
inline std::vector<Vec3> separated_positions(std::size_t n, double L, uint64_t seed) {
  std::vector<Vec3> pos;
  RandomStream r(seed, Stream::Test, 78, 0);
  while (pos.size() < n) {
    const Vec3 p{L * r.uniform(), L * r.uniform(), L * r.uniform()};
    bool free = true;
    for (std::size_t j = 0; free && j < pos.size(); ++j) {
      Vec3 d = p - pos[j];
      for (int k = 0; k < 3; ++k) d[k] -= L * std::round(d[k] / L);
      free = norm2(d) >= 1.0;
    }
    if (free) pos.push_back(p);
  }
  return pos;
}

// Frame `frame` of a trajectory of `n` particles in a box of side L.
inline Snapshot shuffled_frame(std::size_t n, double L, uint64_t frame, uint64_t seed = 7) {
  Snapshot s;
  s.box_length = L;
  s.time = 12.5 * double(frame) + 0.1;
  s.pos = separated_positions(n, L, seed * 1000 + frame);
  s.vel = maxwellian(n, seed * 1000 + frame);
  s.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.id[i] = uint32_t(i);
  RandomStream r(seed, Stream::Test, 77, frame);
  for (std::size_t i = n - 1; i > 0; --i)
    std::swap(s.id[i], s.id[std::size_t(r.uniform() * double(i + 1)) % (i + 1)]);
  return s;
}

// The same frame with its particles listed in id order (what H5mdReader returns).
inline Snapshot sorted_by_id(const Snapshot& s) {
  Snapshot out;
  out.time = s.time;
  out.box_length = s.box_length;
  for (std::size_t i : id_order(s.id, s.pos.size())) {
    out.id.push_back(s.id.empty() ? uint32_t(i) : s.id[i]);
    out.pos.push_back(s.pos[i]);
    out.vel.push_back(s.vel[i]);
  }
  return out;
}

}  // namespace grangas::test
