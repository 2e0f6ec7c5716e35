// tests/cli/test_cli_initial.cpp — bad system.initial files through the binary: one stderr line
// naming the file and what is wrong, exit code 2, and no run directory written.
#include <algorithm>
#include <string>
#include <vector>

#include "cli/cli_fixture.hpp"

namespace {

using namespace grangas_cli_test;
namespace fs = std::filesystem;

class CliInitial : public Cli {
 protected:
  // Runs `grangas run` from `file` and checks the refusal.
  void expect_refused(const fs::path& file, const std::string& needle,
                      const std::vector<std::string>& extra = {}) {
    const fs::path out = dir_ / "out";
    std::vector<std::string> args = {"run", "--out", out.string(),
                                     "-q",  "--set", "system.initial=\"" + file.string() + "\""};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "a refused run wrote " << out;
  }
  // An extended-XYZ frame of `rows` spheres on a line, 1.5 apart, declaring `declared`.
  void xyz(const fs::path& p, int declared, int rows,
           const std::string& lattice = "9 0 0 0 9 0 0 0 9", double second_x = 1.6) {
    std::string t = std::to_string(declared) + "\nLattice=\"" + lattice +
                    "\" Properties=species:S:1:pos:R:3:velo:R:3 pbc=\"T T T\"\n";
    for (int i = 0; i < rows; ++i) {
      const double x = i == 1 ? second_x : 0.1 + 1.5 * i;
      t += "X " + std::to_string(x) + " 0.5 0.5 0.1 -0.2 " + std::to_string(0.01 * i) + "\n";
    }
    write(p, t);
  }
};

TEST_F(CliInitial, MissingFile) {
  expect_refused(dir_ / "nope.h5", "no such file");
}

TEST_F(CliInitial, ADirectoryIsNamedAsOne) {
  fs::create_directories(dir_ / "state.h5");
  expect_refused(dir_ / "state.h5", "is a directory");
}

// One speed of 1e300 made the kinetic energy infinite and the run hang at 0.0 %.
TEST_F(CliInitial, AFarTooFastParticleIsRefused) {
  write(dir_ / "fast.xyz",
        "4\nLattice=\"9 0 0 0 9 0 0 0 9\" Properties=species:S:1:pos:R:3:velo:R:3 pbc=\"T T T\"\n"
        "X 0.1 0.5 0.5 0.1 -0.2 0\nX 1.6 0.5 0.5 1e300 0 0\nX 3.1 0.5 0.5 0 0 0\n"
        "X 4.6 0.5 0.5 0 0 0.1\n");
  expect_refused(dir_ / "fast.xyz", "particle 1 has speed 1e+300 outside the allowed range [0, ",
                 {"--set", "forcing.kind=none", "--set", "run.protocol=cooling"});
}

TEST_F(CliInitial, TruncatedHdf5) {
  write(dir_ / "bad.h5", std::string("\x89HDF\r\n\x1a\n", 8) + std::string(40, '\0'));
  expect_refused(dir_ / "bad.h5", "bad.h5");
}

TEST_F(CliInitial, NotHdf5) {
  write(dir_ / "text.h5", "hello\n");
  expect_refused(dir_ / "text.h5", "not an HDF5 file");
}

TEST_F(CliInitial, TruncatedXyzWrongN) {
  xyz(dir_ / "short.xyz", 5, 4);
  expect_refused(dir_ / "short.xyz", "truncated: frame 0 declares 5 particles");
}

TEST_F(CliInitial, Overlap) {
  xyz(dir_ / "overlap.xyz", 4, 4, "9 0 0 0 9 0 0 0 9", 0.6);
  expect_refused(dir_ / "overlap.xyz", "particles 0 and 1 overlap: distance 0.5");
}

TEST_F(CliInitial, BoxNotACube) {
  xyz(dir_ / "box.xyz", 4, 4, "9 0 0 0 8 0 0 0 9");
  expect_refused(dir_ / "box.xyz", "not a cube");
}

TEST_F(CliInitial, AnotherNOrBoxIsRefusedByName) {
  xyz(dir_ / "ok.xyz", 4, 4);
  expect_refused(dir_ / "ok.xyz", "system.n_particles = 5 disagrees with system.initial",
                 {"--set", "system.n_particles=5"});
  expect_refused(dir_ / "ok.xyz", "system.box_length = 8 disagrees with system.initial",
                 {"--set", "system.box_length=8"});
}

// A mixture's file (species names, masses, radii) for a run without [[species]], and a sphere
// of negative radius whatever the run.
TEST_F(CliInitial, SpeciesTheRunCannotHaveAreRefused) {
  const std::string head =
      "4\nLattice=\"9 0 0 0 9 0 0 0 9\" "
      "Properties=species:S:1:pos:R:3:masses:R:1:momenta:R:3:radius:R:1 pbc=\"T T T\"\n";
  write(dir_ / "mix.xyz", head +
                              "Ar 0.1 0.5 0.5 1 0.1 0 0 0.5\nXe 2.6 0.5 0.5 8 0 0.1 0 1\n"
                              "Ar 5.1 0.5 0.5 1 0 0 0.1 0.5\nXe 7.6 4.5 0.5 8 0 0 0 1\n");
  expect_refused(dir_ / "mix.xyz",
                 "holds 2 species (Ar, Xe); the configuration has no [[species]] to run them");
  write(dir_ / "neg.xyz", head +
                              "X 0.1 0.5 0.5 1 0.1 0 0 -0.5\nX 1.6 0.5 0.5 1 0 0.1 0 -0.5\n"
                              "X 3.1 0.5 0.5 1 0 0 0.1 -0.5\nX 4.6 0.5 0.5 1 0 0 0 -0.5\n");
  expect_refused(dir_ / "neg.xyz", "its species 'X' has diameter -1 (must be finite and > 0)");
}

TEST_F(CliInitial, GoodFileRuns) {
  xyz(dir_ / "ok.xyz", 4, 4);
  const fs::path out = dir_ / "out";
  const Result r = run({"run", "--out", out.string(), "-q", "--set",
                        "system.initial=\"" + (dir_ / "ok.xyz").string() + "\"", "--set",
                        "forcing.kind=none", "--set", "run.protocol=cooling", "--set",
                        "run.cooling_collisions=1", "--set", "run.cooling_samples=3"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "cooling.json"));
  EXPECT_TRUE(fs::exists(out / "final.h5"));
}

}  // namespace
