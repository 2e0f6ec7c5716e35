// tests/h5md/h5md_fixture.cpp — writes OUTDIR/trajectory.h5 (H5MD), trajectory.xyz,
// trajectory.lammpsdump and expected.json (the same frames in id order: time, box, positions,
// velocities) so that test_mdanalysis.py can check what third-party readers make of them.
// With --species the frames are a mixture, species "Ar" (sigma 1, m 1) and "Xe" (sigma 2,
// m 8; every third id), and expected.json lists each id's species (test_species_readers.py).
// Usage: h5md_fixture OUTDIR [--species]
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "h5md/trajectory_fixture.hpp"
#include "io/config.hpp"
#include "io/trajectory_output.hpp"

int main(int argc, char** argv) {
  using namespace grangas;
  const bool mix = argc == 3 && std::string(argv[2]) == "--species";
  if (argc != 2 && !mix) {
    std::fprintf(stderr, "usage: h5md_fixture OUTDIR [--species]\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const std::size_t n = 64;
  const double L = 6.5;
  OutputConfig cfg;
  cfg.snapshots = true;
  cfg.snapshot_format = "all";
  TrajectoryOutput out(cfg, dir, L, n, "[system]\nn_particles = 64\n");
  nlohmann::json expected = {{"n", n}, {"box_length", L}, {"frames", nlohmann::json::array()}};
  for (uint64_t k = 0; k < 3; ++k) {
    Snapshot s = test::shuffled_frame(n, L, k);
    if (mix) {
      s.species_name = {"Ar", "Xe"};
      s.species_diameter = {1.0, 2.0};
      s.species_mass = {1.0, 8.0};
      for (uint32_t id : s.id) s.species.push_back(uint8_t(id % 3 == 0));
    }
    out.append(s, int64_t(10 * k));
    const Snapshot sorted = test::sorted_by_id(s);
    nlohmann::json f = {{"time", s.time}, {"step", 10 * k}, {"id", sorted.id}};
    if (mix)
      for (uint32_t id : sorted.id) f["species"].push_back(int(id % 3 == 0));
    for (std::size_t i = 0; i < n; ++i) {
      f["pos"].push_back({sorted.pos[i].x, sorted.pos[i].y, sorted.pos[i].z});
      f["vel"].push_back({sorted.vel[i].x, sorted.vel[i].y, sorted.vel[i].z});
    }
    expected["frames"].push_back(f);
  }
  out.close();
  std::ofstream(dir / "expected.json") << expected.dump();
  return 0;
}
