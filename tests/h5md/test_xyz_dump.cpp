// Extended XYZ and LAMMPS dump layouts (what OVITO parses), exact number round trip, append
// mode, the run's TrajectoryOutput (.part until close) and the output.snapshot_format key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "h5md/trajectory_fixture.hpp"
#include "io/config.hpp"
#include "io/h5md.hpp"
#include "io/trajectory_output.hpp"
#include "io/xyz_dump.hpp"

namespace grangas {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The numbers of a row, read back with strtod (exact for shortest round-trip text).
std::vector<double> numbers(const std::string& row, int skip) {
  std::istringstream in(row);
  std::string w;
  std::vector<double> v;
  for (int k = 0; in >> w; ++k)
    if (k >= skip) v.push_back(std::strtod(w.c_str(), nullptr));
  return v;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::path(::testing::TempDir()) / ("grangas_xyz_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(ExtXyz, FrameLayoutAndExactNumbersInIdOrder) {
  const Snapshot s = test::shuffled_frame(20, 7.5, 3);
  const Snapshot sorted = test::sorted_by_id(s);
  const std::vector<std::string> l = lines(extxyz_frame(s));
  ASSERT_EQ(l.size(), 22u);
  EXPECT_EQ(l[0], "20");
  EXPECT_EQ(l[1],
            "Lattice=\"7.5 0 0 0 7.5 0 0 0 7.5\" "
            "Properties=species:S:1:pos:R:3:masses:R:1:momenta:R:3 Time=37.6 pbc=\"T T T\"");
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(l[2 + i].substr(0, 2), "X ");
    const std::vector<double> v = numbers(l[2 + i], 1);
    ASSERT_EQ(v.size(), 7u);
    EXPECT_EQ(v[3], 1.0);  // mass
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(v[a], sorted.pos[i][a]);
      EXPECT_EQ(v[4 + a], sorted.vel[i][a]);  // momentum = velocity at m = 1
    }
  }
}

TEST(LammpsDump, FrameLayoutOneBasedIds) {
  const Snapshot s = test::shuffled_frame(12, 4.0, 1);
  const Snapshot sorted = test::sorted_by_id(s);
  const std::vector<std::string> l = lines(lammps_frame(s, 17));
  ASSERT_EQ(l.size(), 9u + 12u);
  const std::vector<std::string> head = {"ITEM: TIMESTEP",
                                         "17",
                                         "ITEM: NUMBER OF ATOMS",
                                         "12",
                                         "ITEM: BOX BOUNDS pp pp pp",
                                         "0 4",
                                         "0 4",
                                         "0 4",
                                         "ITEM: ATOMS id type x y z vx vy vz radius v_time"};
  for (std::size_t k = 0; k < head.size(); ++k) EXPECT_EQ(l[k], head[k]);
  for (std::size_t i = 0; i < 12; ++i) {
    const std::vector<double> v = numbers(l[9 + i], 0);
    ASSERT_EQ(v.size(), 10u);
    EXPECT_EQ(v[0], double(sorted.id[i] + 1));
    EXPECT_EQ(v[1], 1.0);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(v[2 + a], sorted.pos[i][a]);
      EXPECT_EQ(v[5 + a], sorted.vel[i][a]);
    }
    EXPECT_EQ(v[8], 0.5);     // radius
    EXPECT_EQ(v[9], s.time);  // the frame's time, exactly
  }
}

TEST(TextTrajectories, WriteReplacesAndAppendAdds) {
  const fs::path d = temp_dir("append");
  std::vector<Snapshot> f = {test::shuffled_frame(5, 4.0, 0), test::shuffled_frame(5, 4.0, 1)};
  write_extxyz(d / "t.xyz", f);
  write_extxyz(d / "t.xyz", f);  // replaces, does not add
  EXPECT_EQ(lines(slurp(d / "t.xyz")).size(), 2u * 7u);
  write_extxyz(d / "t.xyz", std::span<const Snapshot>(f).first(1), true);
  EXPECT_EQ(lines(slurp(d / "t.xyz")).size(), 3u * 7u);
  write_lammps_dump(d / "t.dump", f, false, 10);
  write_lammps_dump(d / "t.dump", std::span<const Snapshot>(f).first(1), true, 12);
  const std::vector<std::string> l = lines(slurp(d / "t.dump"));
  ASSERT_EQ(l.size(), 3u * 14u);
  EXPECT_EQ(l[1], "10");
  EXPECT_EQ(l[15], "11");
  EXPECT_EQ(l[29], "12");
  Snapshot bad = f[0];
  bad.vel.pop_back();
  EXPECT_THROW(extxyz_frame(bad), std::invalid_argument);
  fs::remove_all(d);
}

TEST(TrajectoryOutput, AllFormatsArePublishedOnlyOnClose) {
  const fs::path d = temp_dir("all");
  OutputConfig cfg;
  cfg.snapshots = true;
  cfg.snapshot_format = "all";
  {
    TrajectoryOutput out(cfg, d, 4.0, 8, "[system]\n");
    out.append(test::shuffled_frame(8, 4.0, 0));
    out.append(test::shuffled_frame(8, 4.0, 1));
    for (const char* name : {"trajectory.h5", "trajectory.xyz", "trajectory.lammpsdump"}) {
      EXPECT_FALSE(fs::exists(d / name)) << name;
      EXPECT_TRUE(fs::exists(d / (std::string(name) + ".part"))) << name;
    }
    out.close();
    EXPECT_EQ(out.files().size(), 3u);
  }
  EXPECT_EQ(H5mdReader(d / "trajectory.h5").frames(), 2u);
  EXPECT_EQ(lines(slurp(d / "trajectory.xyz")).size(), 2u * 10u);
  EXPECT_EQ(lines(slurp(d / "trajectory.lammpsdump")).size(), 2u * 17u);
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_NE(e.path().extension(), ".part") << e.path();

  cfg.snapshots = false;  // off: nothing at all
  const fs::path d2 = temp_dir("off");
  TrajectoryOutput off(cfg, d2, 4.0, 8);
  off.append(test::shuffled_frame(8, 4.0, 0));
  off.close();
  EXPECT_FALSE(off.enabled());
  EXPECT_TRUE(fs::is_empty(d2));
  fs::remove_all(d);
  fs::remove_all(d2);
}

TEST(TrajectoryOutput, ResumesEveryFormatAtTheCheckpoint) {
  const fs::path d = temp_dir("resume");
  OutputConfig cfg;
  cfg.snapshots = true;
  cfg.snapshot_format = "all";
  std::vector<Snapshot> f;
  for (uint64_t k = 0; k < 3; ++k) f.push_back(test::shuffled_frame(6, 4.0, k));
  {
    TrajectoryOutput out(cfg, d, 4.0, 6);
    for (const Snapshot& s : f) out.append(s);
  }  // died after 3 frames, checkpoint after 1
  {
    TrajectoryOutput out(cfg, d, 4.0, 6, "", 1);
    out.append(f[2]);
    out.close();
  }
  EXPECT_EQ(H5mdReader(d / "trajectory.h5").frames(), 2u);
  const std::string want_xyz = extxyz_frame(f[0]) + extxyz_frame(f[2]);
  EXPECT_EQ(slurp(d / "trajectory.xyz"), want_xyz);
  EXPECT_EQ(slurp(d / "trajectory.lammpsdump"), lammps_frame(f[0], 0) + lammps_frame(f[2], 1));
  {  // Published, then the run died before its final checkpoint (2 data sets): done again.
    TrajectoryOutput out(cfg, d, 4.0, 6, "", 2);
    out.close();
  }
  EXPECT_EQ(H5mdReader(d / "trajectory.h5").frames(), 2u);
  EXPECT_EQ(slurp(d / "trajectory.xyz"), want_xyz);
  // More frames than the file holds cannot be continued.
  cfg.snapshot_format = "extxyz";
  EXPECT_THROW(TrajectoryOutput(cfg, d, 4.0, 6, "", 3), std::runtime_error);
  fs::remove_all(d);
}

TEST(SnapshotFormatKey, DefaultsParsesAndRejects) {
  EXPECT_EQ(parse_config("").output.snapshot_format, "h5md");
  const Config c = parse_config("[output]\nsnapshots = true\nsnapshot_format = \"all\"\n");
  EXPECT_EQ(c.output.snapshot_format, "all");
  EXPECT_EQ(parse_config(to_toml(c)), c);
  EXPECT_EQ(parse_config("", {"output.snapshot_format=lammps"}).output.snapshot_format, "lammps");
  try {
    parse_config("", {"output.snapshot_format=pdb"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("output.snapshot_format"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace grangas
