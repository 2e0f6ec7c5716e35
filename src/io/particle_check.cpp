// io/particle_check.cpp — the shared check of a set of particles (particle_check.hpp).
#include "io/particle_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace grangas {

namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string vec(const Vec3& v) {
  return fmt::format("({:.17g}, {:.17g}, {:.17g})", v.x, v.y, v.z);
}

}  // namespace

std::optional<std::string> particle_problem(std::vector<Vec3>& pos, const std::vector<Vec3>& vel,
                                            double box_length, const ParticleCheck& how,
                                            const std::vector<uint32_t>* ids) {
  const std::size_t n = pos.size();
  if (vel.size() != n) return fmt::format("{} positions but {} velocities", n, vel.size());
  if (ids && ids->size() != n) return fmt::format("{} ids for {} particles", ids->size(), n);
  if (n < 2) return fmt::format("{} particles (at least 2)", n);
  const double l = box_length;
  if (!(std::isfinite(l) && l >= 3.0))
    return fmt::format("box length {} is not a finite length of at least 3 particle diameters", l);
  auto name = [&](std::size_t i) { return ids ? (*ids)[i] : uint64_t(i); };
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(pos[i])) return fmt::format("particle {} has position {}", name(i), vec(pos[i]));
    if (!finite(vel[i])) return fmt::format("particle {} has velocity {}", name(i), vec(vel[i]));
    for (int k = 0; k < 3; ++k) {
      double& x = pos[i][k];
      if (x >= 0 && x < l) continue;
      if (!how.wrap)
        return fmt::format("particle {} at {} is outside the box [0, {:.17g})", name(i),
                           vec(pos[i]), l);
      x -= l * std::floor(x / l);
      if (x >= l) x = 0;
    }
  }
  if (ids) {  // each id once: a counting pass, O(N) for ids 0..N-1, sorted otherwise
    std::vector<uint32_t> sorted(*ids);
    std::sort(sorted.begin(), sorted.end());
    const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
    if (dup != sorted.end()) return fmt::format("id {} appears more than once", *dup);
  }
  if (how.radius && how.radius->size() != n)
    return fmt::format("{} radii for {} particles", how.radius->size(), n);
  double volume = double(n) * M_PI / 6.0;  // sigma = 1
  if (how.radius) {
    volume = 0;
    for (double r : *how.radius) volume += 4.0 / 3.0 * M_PI * r * r * r;
  }
  const double nu = volume / (l * l * l);
  if (!(nu <= 0.74048048969306104))  // no packing of spheres is denser (Kepler, Hales)
    return fmt::format("{} spheres do not fit a box of side {} (volume fraction {:.4g})", n, l, nu);
  if (const auto o = find_overlap(pos, l, how.min_distance, how.radius)) {
    if (!how.radius)
      return fmt::format("particles {} and {} overlap: distance {:.12g} < sigma = 1", name(o->a),
                         name(o->b), o->distance);
    return fmt::format("particles {} and {} overlap: distance {:.12g} < sigma_ij = {:.12g}",
                       name(o->a), name(o->b), o->distance,
                       (*how.radius)[o->a] + (*how.radius)[o->b]);
  }
  return std::nullopt;
}

std::optional<OverlapPair> find_overlap(const std::vector<Vec3>& pos, double box_length,
                                        double min_distance, const std::vector<double>* radius) {
  const double l = box_length;
  // The widest reach of a pair: min_distance, or sigma_max times it for a mixture.
  double reach = min_distance;
  if (radius) {
    double r_max = 0;
    for (double r : *radius) r_max = std::max(r_max, r);
    reach = 2 * r_max * min_distance;
  }
  // Cells at least `reach` wide; in a dilute box no finer than ~8 per particle (a box of
  // side 10^4 would otherwise ask for 10^12 cells).
  const double cap = 2.0 * std::cbrt(double(pos.size())) + 3.0;
  const int m = int(
      std::clamp(std::floor(l / std::max(1.0, reach)), 3.0, std::max(3.0, std::min(cap, 1023.0))));
  const double w = l / m;
  auto cell_of = [&](double x) { return std::min(m - 1, std::max(0, int(x / w))); };
  // Counting sort of the particles by cell.
  std::vector<uint32_t> start(std::size_t(m) * m * m + 1, 0), order(pos.size());
  std::vector<uint32_t> cell(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    cell[i] = uint32_t((cell_of(pos[i].x) * m + cell_of(pos[i].y)) * m + cell_of(pos[i].z));
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < pos.size(); ++i) order[fill[cell[i]]++] = uint32_t(i);
  std::optional<OverlapPair> best;
  double best2 = min_distance * min_distance;  // of distance / sigma_ij with radii

  for (std::size_t i = 0; i < pos.size(); ++i) {
    const int cx = int(cell[i]) / (m * m), cy = (int(cell[i]) / m) % m, cz = int(cell[i]) % m;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const int c = (((cx + dx + m) % m) * m + (cy + dy + m) % m) * m + (cz + dz + m) % m;
          for (uint32_t q = start[c]; q < start[c + 1]; ++q) {
            const uint32_t j = order[q];
            if (j <= i) continue;
            Vec3 d = pos[j] - pos[i];
            for (int k = 0; k < 3; ++k) d[k] -= l * std::round(d[k] / l);
            const double r2 = norm2(d);
            const double s = radius ? (*radius)[i] + (*radius)[j] : 1.0;
            if (r2 < best2 * s * s) {
              best2 = r2 / (s * s);
              best = OverlapPair{i, j, std::sqrt(r2)};
            }
          }
        }
  }
  return best;
}

}  // namespace grangas
