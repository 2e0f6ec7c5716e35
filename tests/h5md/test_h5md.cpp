// H5mdWriter -> H5mdReader round trip bit for bit, the H5MD 1.1 metadata, id ordering, the
// .part / rename-on-close protocol, and rejected snapshots.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "h5md/trajectory_fixture.hpp"
#include "io/h5_file.hpp"
#include "io/h5md.hpp"

namespace grangas {
namespace {

namespace fs = std::filesystem;

class H5md : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("grangas_h5md_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST_F(H5md, RoundTripIsBitForBitInIdOrder) {
  const std::size_t n = 257;  // not a multiple of anything
  const double L = 9.25;
  const fs::path path = dir_ / "trajectory.h5";
  std::vector<Snapshot> frames;
  {
    H5mdWriter w(path, L, n, "9.9.9", "[system]\nn_particles = 257\n");
    for (uint64_t k = 0; k < 4; ++k) {
      frames.push_back(test::shuffled_frame(n, L, k));
      w.append(frames.back());
    }
    EXPECT_EQ(w.frames(), 4u);
    w.close();
  }
  const H5mdReader r(path);
  ASSERT_EQ(r.frames(), 4u);
  EXPECT_EQ(r.n_particles(), n);
  EXPECT_EQ(r.box_length(), L);
  for (std::size_t k = 0; k < 4; ++k) {
    const Snapshot want = test::sorted_by_id(frames[k]);
    const Snapshot got = r.read(k);
    EXPECT_EQ(r.step(k), int64_t(k));
    EXPECT_TRUE(same_bits(got.time, want.time));
    EXPECT_EQ(got.box_length, L);
    ASSERT_EQ(got.id, want.id);
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) {
        ASSERT_TRUE(same_bits(got.pos[i][a], want.pos[i][a])) << k << " " << i;
        ASSERT_TRUE(same_bits(got.vel[i][a], want.vel[i][a])) << k << " " << i;
      }
  }
  EXPECT_THROW(r.read(4), std::out_of_range);
  // In the engine's order: the snapshot exactly as it was appended.
  for (std::size_t k = 0; k < 4; ++k) {
    const Snapshot got = r.read_engine_order(k);
    EXPECT_EQ(got.id, frames[k].id);
    EXPECT_TRUE(same_bits(got.pos, frames[k].pos));
    EXPECT_TRUE(same_bits(got.vel, frames[k].vel));
  }
}

TEST_F(H5md, WritesTheH5mdMetadataMdanalysisNeeds) {
  const fs::path path = dir_ / "t.h5";
  H5mdWriter w(path, 5.0, 10, "1.2.3", "x = 1\n");
  w.append(test::shuffled_frame(10, 5.0, 0), 40);
  w.append(test::shuffled_frame(10, 5.0, 1), 41);
  w.close();
  using namespace h5;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  int32_t version[2] = {0, 0};
  const hid_t a = H5Aopen_by_name(f, "h5md", "version", H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  H5Aread(a, H5T_NATIVE_INT32, version);
  H5Aclose(a);
  EXPECT_EQ(version[0], 1);
  EXPECT_EQ(version[1], 1);
  for (const char* attr : {"h5md/author", "h5md/creator"})
    EXPECT_GT(H5Aexists_by_name(f, attr, "name", H5P_DEFAULT), 0) << attr;
  EXPECT_GT(H5Aexists_by_name(f, "particles/all/box", "boundary", H5P_DEFAULT), 0);
  EXPECT_EQ(dims(f, "particles/all/box/edges/value"), (std::vector<uint64_t>{2, 3, 3}));
  EXPECT_EQ(dims(f, "particles/all/position/value"), (std::vector<uint64_t>{2, 10, 3}));
  EXPECT_EQ(read_i64(f, "particles/all/velocity/step"), (std::vector<int64_t>{40, 41}));
  EXPECT_EQ(read_i64(f, "particles/all/box/edges/step"), (std::vector<int64_t>{40, 41}));
  EXPECT_EQ(dims(f, "particles/all/engine_order/value"), (std::vector<uint64_t>{2, 10}));
  EXPECT_EQ(read_i64(f, "particles/all/id").size(), 10u);
  EXPECT_TRUE(exists(f, "parameters/config_toml"));
  const std::vector<double> e = read_row_f64(f, "particles/all/box/edges/value", 1);
  EXPECT_EQ(e, (std::vector<double>{5, 0, 0, 0, 5, 0, 0, 0, 5}));
  // value is chunked (extendable): one frame per chunk.
  const hid_t ds = H5Dopen2(f, "particles/all/position/value", H5P_DEFAULT);
  const hid_t pl = H5Dget_create_plist(ds);
  EXPECT_EQ(H5Pget_layout(pl), H5D_CHUNKED);
  H5Pclose(pl);
  H5Dclose(ds);
  H5Fclose(f);
}

TEST_F(H5md, NothingIsPublishedBeforeClose) {
  const fs::path path = dir_ / "trajectory.h5";
  {
    H5mdWriter w(path, 5.0, 10, "x");
    w.append(test::shuffled_frame(10, 5.0, 0));
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(fs::exists(w.part_path()));
    // A crashed run's .part holds the frames flushed so far.
    EXPECT_EQ(H5mdReader(w.part_path()).frames(), 1u);
  }  // destroyed without close(): an interrupted run
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE(fs::exists(dir_ / "trajectory.h5.part"));
  EXPECT_EQ(H5mdReader(dir_ / "trajectory.h5.part").frames(), 1u);

  H5mdWriter w(path, 5.0, 10, "x");  // a new run replaces the stale .part
  w.close();
  w.close();  // idempotent
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir_ / "trajectory.h5.part"));
  EXPECT_EQ(H5mdReader(path).frames(), 0u);
}

TEST_F(H5md, ResumeKeepsTheCheckpointedFramesAndDropsLaterOnes) {
  const fs::path path = dir_ / "trajectory.h5";
  std::vector<Snapshot> f;
  for (uint64_t k = 0; k < 4; ++k) f.push_back(test::shuffled_frame(30, 5.0, k));
  {
    H5mdWriter w(path, 5.0, 30, "x");
    for (int k = 0; k < 3; ++k) w.append(f[k]);
  }  // the run died after frame 2; its checkpoint holds 2 data sets
  EXPECT_THROW(H5mdWriter::resume(path, 5.0, 30, 4), std::runtime_error);  // only 3 there
  EXPECT_THROW(H5mdWriter::resume(path, 5.0, 31, 2), std::runtime_error);
  EXPECT_THROW(H5mdWriter::resume(dir_ / "other.h5", 5.0, 30, 2), std::runtime_error);
  {
    H5mdWriter w = H5mdWriter::resume(path, 5.0, 30, 2);
    EXPECT_EQ(w.frames(), 2u);
    Snapshot stranger = f[2];
    stranger.id[0] = 1000;  // the ids of the kept frames are checked
    EXPECT_THROW(w.append(stranger), std::invalid_argument);
    w.append(f[2]);
    w.append(f[3]);
    w.close();
  }
  const H5mdReader r(path);
  ASSERT_EQ(r.frames(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(r.step(k), int64_t(k));
    EXPECT_TRUE(same_bits(r.read(k).pos, test::sorted_by_id(f[k]).pos)) << k;
  }
  {
    H5mdWriter w(path, 5.0, 30, "x");
    w.append(f[0]);
  }
  H5mdWriter w = H5mdWriter::resume(path, 5.0, 30, 0);  // checkpoint before the first set
  w.append(f[1]);
  w.close();
  EXPECT_EQ(H5mdReader(path).frames(), 1u);
  EXPECT_TRUE(same_bits(H5mdReader(path).read(0).vel, test::sorted_by_id(f[1]).vel));
}

// A checkpoint before the first data set keeps no frame: a damaged or missing .part is laid
// out anew instead of failing the resume (and one holding frames still must be intact).
TEST_F(H5md, ResumeWithNoFrameToKeepRecreatesADamagedPart) {
  const fs::path path = dir_ / "trajectory.h5", part = dir_ / "trajectory.h5.part";
  const Snapshot f = test::shuffled_frame(30, 5.0, 7);
  for (const std::string damage : {"garbage", "empty", "missing"}) {
    fs::remove(part);
    if (damage != "missing") std::ofstream(part) << (damage == "garbage" ? "not HDF5\n" : "");
    EXPECT_THROW(H5mdWriter::resume(path, 5.0, 30, 1), std::runtime_error) << damage;
    H5mdWriter w = H5mdWriter::resume(path, 5.0, 30, 0, "9.9.9", "[system]\n");
    EXPECT_EQ(w.frames(), 0u) << damage;
    w.append(f);
    w.close();
    const H5mdReader r(path);
    ASSERT_EQ(r.frames(), 1u) << damage;
    EXPECT_TRUE(same_bits(r.read(0).pos, test::sorted_by_id(f).pos)) << damage;
    fs::remove(path);
  }
}

TEST_F(H5md, RejectsSnapshotsThatDoNotFit) {
  H5mdWriter w(dir_ / "t.h5", 5.0, 10, "x");
  EXPECT_THROW(w.append(test::shuffled_frame(11, 5.0, 0)), std::invalid_argument);
  EXPECT_THROW(w.append(test::shuffled_frame(10, 6.0, 0)), std::invalid_argument);
  Snapshot dup = test::shuffled_frame(10, 5.0, 0);
  dup.id[3] = dup.id[4];
  EXPECT_THROW(w.append(dup), std::invalid_argument);
  w.append(test::shuffled_frame(10, 5.0, 0));
  Snapshot other = test::shuffled_frame(10, 5.0, 1);
  other.id[0] = 99;
  EXPECT_THROW(w.append(other), std::invalid_argument);
  EXPECT_EQ(w.frames(), 1u);
  w.close();  // the rejected frames left the file intact
  EXPECT_EQ(H5mdReader(dir_ / "t.h5").frames(), 1u);
  EXPECT_THROW(w.append(test::shuffled_frame(10, 5.0, 0)), std::logic_error);
}

TEST_F(H5md, ReaderNamesWhatIsWrong) {
  EXPECT_THROW(H5mdReader(dir_ / "missing.h5"), std::runtime_error);
  { std::ofstream(dir_ / "text.h5") << "not hdf5\n"; }
  try {
    H5mdReader r(dir_ / "text.h5");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("text.h5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace grangas
