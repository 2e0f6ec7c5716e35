// tests/cli/test_cli_species_files.cpp — `grangas run` of the mixture example with
// output.snapshots writes the species into every trajectory file and final.h5: H5MD's species
// enumeration with the config's names, diameters and masses, the counts of the config, the
// extended-XYZ species column and the LAMMPS dump's types (docs/formats.md, "Species"). A
// mixture of spheres smaller than sigma = 1 is checked at sigma_ij when its checkpoint is
// resumed and its frames analyzed (at sigma = 1 it was refused as overlapping).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_fixture.hpp"
#include "io/h5md.hpp"
#include "io/particle_check.hpp"

namespace {

using namespace grangas_cli_test;
namespace fs = std::filesystem;

class CliSpeciesFiles : public Cli {};

TEST_F(CliSpeciesFiles, MixtureRunWritesItsSpeciesIntoEveryTrajectoryFile) {
  // examples/mixture.toml: "small" (sigma 1, m 1) and "big" (sigma 2, m 8), half each; made
  // small, dilute and short here (N = 128 at nu = 0.1: so few lattice sites of the big sphere's
  // spacing do not hold the example's 0.214; two data sets five mean collision times apart).
  const fs::path example = fs::path(GRANGAS_SOURCE_DIR) / "examples" / "mixture.toml";
  ASSERT_TRUE(fs::exists(example)) << example;
  const fs::path out = dir_ / "out";
  const Result r =
      run({"run", example.string(), "--out", out.string(), "-q", "--set", "system.n_particles=128",
           "--set", "system.volume_fraction=0.1", "--set", "run.data_sets=2", "--set",
           "run.data_set_interval=5", "--set", "run.equilibration=5", "--set",
           "output.snapshots=true", "--set", "output.snapshot_format=\"all\""});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const fs::path file : {out / "trajectory.h5", out / "final.h5"}) {
    const grangas::H5mdReader h5(file);
    const grangas::Snapshot s = h5.read(h5.frames() - 1);
    ASSERT_TRUE(s.has_species()) << file;
    EXPECT_EQ(s.species_name, (std::vector<std::string>{"small", "big"})) << file;
    EXPECT_EQ(s.species_diameter, (std::vector<double>{1.0, 2.0})) << file;
    EXPECT_EQ(s.species_mass, (std::vector<double>{1.0, 8.0})) << file;
    EXPECT_EQ(std::count(s.species.begin(), s.species.end(), 1), 64) << file;
  }
  EXPECT_EQ(grangas::H5mdReader(out / "trajectory.h5").frames(), 2u);
  // The text formats: species names in the XYZ species column, types 1 and 2 in the dump.
  std::ifstream xyz(out / "trajectory.xyz");
  std::string line;
  std::getline(xyz, line);
  std::getline(xyz, line);
  EXPECT_NE(line.find("Properties=species:S:1:pos:R:3:masses:R:1:momenta:R:3:radius:R:1"),
            std::string::npos)
      << line;
  int small = 0, big = 0;
  for (int i = 0; i < 128 && std::getline(xyz, line); ++i) {
    small += line.rfind("small ", 0) == 0;
    big += line.rfind("big ", 0) == 0;
  }
  EXPECT_EQ(small, 64);
  EXPECT_EQ(big, 64);
  std::ifstream dump(out / "trajectory.lammpsdump");
  for (int i = 0; i < 9; ++i) std::getline(dump, line);
  EXPECT_EQ(line, "ITEM: ATOMS id type x y z vx vy vz radius mass v_time");
  int type2 = 0;
  for (int i = 0; i < 128 && std::getline(dump, line); ++i) {
    std::istringstream row(line);
    int id = 0, type = 0;
    row >> id >> type;
    type2 += type == 2;
  }
  EXPECT_EQ(type2, 64);
}

TEST_F(CliSpeciesFiles, SpheresSmallerThanOneAreCheckedAtTheirOwnContactDistance) {
  // sigma 0.5 and 0.7 at nu = 0.2: the number density is ~5x that of unit spheres, so many
  // pairs sit closer than 1 (an overlap only if sigma_ij were taken as 1).
  const fs::path cfg = dir_ / "small.toml", out = dir_ / "out";
  std::ofstream(cfg) << "[system]\nn_particles = 400\nvolume_fraction = 0.2\nrestitution = 0.9\n"
                        "[run]\nequilibration = 5\ndata_sets = 2\ndata_set_interval = 5\n"
                        "[output]\nsnapshots = true\n"
                        "[[species]]\nname = \"a\"\ndiameter = 0.5\nmass = 0.125\nfraction = 0.5\n"
                        "[[species]]\nname = \"b\"\ndiameter = 0.7\nmass = 0.343\nfraction = 0.5\n";
  Result r = run({"run", cfg.string(), "--out", out.string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  const grangas::Snapshot s = grangas::H5mdReader(out / "final.h5").read(0);
  // The premise: some pair is closer than 0.9, an overlap if sigma_ij were taken as 1.
  ASSERT_TRUE(grangas::find_overlap(s.pos, s.box_length, 0.9).has_value());
  r = run({"analyze", out.string()});
  EXPECT_EQ(r.code, 0) << r.err;
  r = run({"run", "--resume", out.string(), "-q", "--set", "run.data_sets=3"});
  EXPECT_EQ(r.code, 0) << r.err;
}

}  // namespace
