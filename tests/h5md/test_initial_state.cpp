// tests/h5md/test_initial_state.cpp — system.initial files (io/initial_state_file.hpp): an H5MD
// or extended-XYZ frame reads back bit for bit, frames are picked as asked, and bad files are
// refused with one line naming the file (the overlap with the pair and its distance). The
// cell-grid overlap search agrees with all pairs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "core/random.hpp"
#include "io/config.hpp"
#include "io/final_state.hpp"
#include "io/h5md.hpp"
#include "io/initial_state_file.hpp"
#include "io/xyz_dump.hpp"

namespace grangas {
namespace {

namespace fs = std::filesystem;

fs::path tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("grangas_initial_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// A simple cubic arrangement with spacing 1.5 (no overlaps) and awkward velocities.
Snapshot state(int side, double time) {
  Snapshot s;
  s.time = time;
  s.box_length = 1.5 * side;
  RandomStream rs(7, Stream::Test, uint64_t(time * 10), 0);
  for (int i = 0; i < side * side * side; ++i) {
    s.id.push_back(uint32_t(i));
    s.pos.push_back(
        {0.1 + 1.5 * (i % side), 0.2 + 1.5 * ((i / side) % side), 0.3 + 1.5 * (i / (side * side))});
    s.vel.push_back({rs.uniform() - 0.5, std::sqrt(2.0) * (rs.uniform() - 0.5), 1.0 / 3.0 + i});
  }
  // Ids out of array order, as the engine stores them.
  std::swap(s.id[0], s.id[5]);
  std::swap(s.pos[0], s.pos[5]);
  std::swap(s.vel[0], s.vel[5]);
  return s;
}

void expect_same_by_id(const Snapshot& s, const InitialState& r) {
  ASSERT_EQ(r.pos.size(), s.pos.size());
  for (size_t k = 0; k < s.id.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(r.pos[s.id[k]][a], s.pos[k][a]);
      EXPECT_EQ(r.vel[s.id[k]][a], s.vel[k][a]);
    }
  }
  EXPECT_EQ(r.box_length, s.box_length);
}

std::string error_of(const std::string& spec) {
  try {
    read_initial_state(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InitialState, H5mdFramesReadBackBitForBit) {
  const fs::path p = tmp("traj.h5");
  const Snapshot a = state(4, 1.0), b = state(4, 2.0);
  {
    H5mdWriter w(p, a.box_length, a.pos.size(), "test");
    w.append(a);
    w.append(b);
    w.close();
  }
  expect_same_by_id(b, read_initial_state(p.string()));  // default: the last frame
  expect_same_by_id(a, read_initial_state(p.string() + ":0"));
  expect_same_by_id(a, read_initial_state(p.string() + ":-2"));
  EXPECT_NE(error_of(p.string() + ":2").find("has no frame 2"), std::string::npos);
}

TEST(InitialState, FinalStateAndXyzReadBackBitForBit) {
  const Snapshot a = state(3, 5.0);
  const fs::path dir = tmp("final");
  fs::create_directories(dir);
  write_final_state(dir, a, "");
  expect_same_by_id(a, read_initial_state((dir / "final.h5").string()));
  const fs::path x = tmp("state.xyz");
  std::vector<Snapshot> frames{state(3, 1.0), a};
  write_extxyz(x, frames);
  expect_same_by_id(a, read_initial_state(x.string()));
  expect_same_by_id(frames[0], read_initial_state(x.string() + ":0"));
}

TEST(InitialState, BadFilesAreRefusedWithOneLine) {
  EXPECT_NE(error_of(tmp("missing.h5").string()).find("no such file"), std::string::npos);
  // Truncated HDF5: the first 100 bytes of a valid file.
  const Snapshot a = state(3, 1.0);
  const fs::path dir = tmp("trunc");
  fs::create_directories(dir);
  write_final_state(dir, a, "");
  fs::resize_file(dir / "final.h5", 100);
  const std::string trunc = error_of((dir / "final.h5").string());
  EXPECT_NE(trunc.find("final.h5"), std::string::npos) << trunc;
  // XYZ that declares more particles than it holds.
  const fs::path x = tmp("short.xyz");
  std::string text = extxyz_frame(a);
  text.resize(text.rfind('\n', text.size() - 2) + 1);  // drop the last row
  std::ofstream(x) << text;
  EXPECT_NE(error_of(x.string()).find("truncated"), std::string::npos) << error_of(x.string());
  // A box that is not a cube.
  const fs::path y = tmp("box.xyz");
  std::string t2 = extxyz_frame(a);
  const size_t at = t2.find("Lattice=\"") + 9;
  t2.replace(at, t2.find(' ', at) - at, "7");
  std::ofstream(y) << t2;
  EXPECT_NE(error_of(y.string()).find("not a cube"), std::string::npos) << error_of(y.string());
  // Two spheres 0.5 apart: the pair and the distance are named.
  Snapshot o = a;
  o.pos[3] = o.pos[2];
  o.pos[3].x += 0.5;
  const fs::path z = tmp("overlap.xyz");
  std::vector<Snapshot> one{o};
  write_extxyz(z, one);
  const std::string ov = error_of(z.string());
  EXPECT_NE(ov.find("particles 2 and 3 overlap: distance 0.5"), std::string::npos) << ov;
  for (const std::string& m : {trunc, ov}) EXPECT_EQ(m.find('\n'), std::string::npos);
}

TEST(InitialState, CellGridOverlapSearchAgreesWithAllPairs) {
  // 300 random points in a box of 8: the closest pair under the minimum image, both ways.
  std::vector<Vec3> pos;
  RandomStream rs(3, Stream::Test, 0, 0);
  const double l = 8.0;
  for (int i = 0; i < 300; ++i)
    pos.push_back({l * rs.uniform(), l * rs.uniform(), l * rs.uniform()});
  double best = 1e9;
  size_t bi = 0, bj = 0;
  for (size_t i = 0; i < pos.size(); ++i)
    for (size_t j = i + 1; j < pos.size(); ++j) {
      Vec3 d = pos[j] - pos[i];
      for (int k = 0; k < 3; ++k) d[k] -= l * std::round(d[k] / l);
      if (norm(d) < best) best = norm(d), bi = i, bj = j;
    }
  const auto o = find_overlap(pos, l, 1.0);
  ASSERT_TRUE(o.has_value());
  EXPECT_EQ(o->a, bi);
  EXPECT_EQ(o->b, bj);
  EXPECT_EQ(o->distance, best);
  EXPECT_FALSE(find_overlap(pos, l, best * 0.999).has_value());
}

TEST(InitialState, ConfigTakesNAndBoxFromTheFileAndRefusesThem) {
  const Snapshot a = state(4, 1.0);
  const fs::path dir = tmp("cfg");
  fs::create_directories(dir);
  write_final_state(dir, a, "");
  const std::string f = (dir / "final.h5").string();
  const Config c = parse_config("", {"system.initial=\"" + f + "\""});
  EXPECT_EQ(c.system.n_particles, 64);
  EXPECT_EQ(c.system.box_length, 6.0);
  EXPECT_EQ(parse_config(to_toml(c)), c);  // round trip
  // The file's own values are accepted (to_toml writes them), others refused by name.
  EXPECT_EQ(parse_config("", {"system.initial=\"" + f + "\"", "system.n_particles=64",
                              "system.box_length=6"}),
            c);
  for (const char* key :
       {"system.n_particles=65", "system.box_length=6.5", "system.volume_fraction=0.1"}) {
    try {
      parse_config("", {"system.initial=\"" + f + "\"", key});
      ADD_FAILURE() << key;
    } catch (const InputError& e) {
      const std::string name = std::string(key).substr(0, std::string(key).find('='));
      EXPECT_NE(std::string(e.what()).find(name + " = "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("disagrees with system.initial"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace grangas
