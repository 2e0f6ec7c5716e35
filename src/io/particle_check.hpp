// io/particle_check.hpp — the one check of a set of particles that grangas is handed: a
// system.initial frame, every frame `grangas analyze` reads, a checkpoint's particles and a
// state given to grangas.Engine. Finite positions and velocities, inside the periodic box
// (or wrapped into it where the caller documents so), ids each once, a packing that fits and
// no two spheres closer than sigma (O(N) on a cell grid). The problem found first is named in
// one phrase with the particle and the value; each caller puts its own file or key in front.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace grangas {

struct ParticleCheck {
  // Positions outside [0, L) are wrapped into the box (system.initial, grangas.Engine) instead
  // of refused (checkpoints, trajectory frames, whose engines wrote them wrapped).
  bool wrap = false;
  // Closest allowed centre distance: sigma less the engine's contact round-off.
  double min_distance = 1.0 - 1e-9;
  // A mixture: each particle's radius sigma_s / 2 (one per row). Then the closest allowed
  // distance of a pair is sigma_ij = r_i + r_j times min_distance, and the packing counts the
  // spheres' own volumes. Null: every sphere has sigma = 1.
  const std::vector<double>* radius = nullptr;
};

// The first problem of (pos, vel) in a cube of side box_length, or nullopt; with `wrap`, pos
// is wrapped in place. `ids` (optional, one per row) name the particles in the phrase and
// must each appear once; without them a particle is named by its row.
std::optional<std::string> particle_problem(std::vector<Vec3>& pos, const std::vector<Vec3>& vel,
                                            double box_length, const ParticleCheck& how = {},
                                            const std::vector<uint32_t>* ids = nullptr);

// The closest pair closer than `min_distance` under the minimum image (O(N), cells of side >=
// min_distance, at most ~8 per particle; needs box_length >= 3), or nullopt. `a < b` are
// indices into pos. With `radius` (one per row) a pair is closer when its distance is below
// (r_a + r_b) min_distance, and the closest is the one of least distance / (r_a + r_b).
struct OverlapPair {
  std::size_t a = 0, b = 0;
  double distance = 0;
};
std::optional<OverlapPair> find_overlap(const std::vector<Vec3>& pos, double box_length,
                                        double min_distance,
                                        const std::vector<double>* radius = nullptr);

}  // namespace grangas
