// results.h5: layout, attributes, config text, extra scalars, atomic replacement.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>

#include <filesystem>

#include "io/results_h5.hpp"
#include "measure/sampler.hpp"
#include "measure/synthetic.hpp"

namespace grangas {
namespace {

std::string read_string_attr(hid_t obj, const char* name) {
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  hid_t t = H5Aget_type(a);
  char* p = nullptr;
  H5Aread(a, t, &p);
  std::string s = p ? p : "";
  H5free_memory(p);
  H5Tclose(t);
  H5Aclose(a);
  return s;
}

TEST(ResultsH5, WritesCurvesWithAttributesAtomically) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("grangas_h5_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  measure::MeasureParams cfg;
  cfg.r_max = 5;
  measure::Sampler s(cfg, 16.0);
  for (int d = 0; d < 2; ++d) s.add(test::wave_snapshot(2000, 16.0, 1, 0.5, 1.0, 20 + d));
  const std::string path = (dir / "results.h5").string();
  const std::string toml = "[measure]\nspeed_bin = 0.1\n";
  write_results_h5(path, s.results(), toml,
                   {{"collision_rate", 1.5}, {"engine", "ed"}, {"ok", true}});
  write_results_h5(path, s.results(), toml, {{"collision_rate", 2.5}});  // replaces the first file
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) ++entries, (void)e;
  EXPECT_EQ(entries, 1);  // no temporary left behind

  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* ds : {"distribution/f/per_set", "distribution/g/mean", "distribution/c",
                         "sonine/orthogonality/std", "sonine/recursion/count",
                         "correlation/parallel/mean", "correlation/pre/per_set", "correlation/r",
                         "correlation/g_r/mean", "data_sets/temperature/per_set", "config_toml"})
    EXPECT_GT(H5Lexists(f, ds, H5P_DEFAULT), 0) << ds;
  hid_t d = H5Dopen2(f, "distribution/f/per_set", H5P_DEFAULT);
  hid_t sp = H5Dget_space(d);
  hsize_t dims[2];
  H5Sget_simple_extent_dims(sp, dims, nullptr);
  EXPECT_EQ(dims[0], 2u);
  EXPECT_EQ(dims[1], 60u);
  H5Sclose(sp);
  H5Dclose(d);
  hid_t g = H5Gopen2(f, "correlation/parallel", H5P_DEFAULT);
  EXPECT_NE(read_string_attr(g, "units").find("<v1|| v2||>/T"), std::string::npos);
  EXPECT_NE(read_string_attr(g, "equation").find("Eq. 23-25"), std::string::npos);
  H5Gclose(g);
  hid_t run = H5Gopen2(f, "run", H5P_DEFAULT);
  double rate = 0;
  hid_t a = H5Aopen(run, "collision_rate", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &rate);
  H5Aclose(a);
  H5Gclose(run);
  EXPECT_EQ(rate, 2.5);
  hid_t c = H5Dopen2(f, "config_toml", H5P_DEFAULT);
  hid_t t = H5Dget_type(c);
  char* text = nullptr;
  H5Dread(c, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text);
  EXPECT_EQ(std::string(text), toml);
  H5free_memory(text);
  H5Tclose(t);
  H5Dclose(c);
  EXPECT_NE(read_string_attr(f, "summary_json").find("sonine_recursion"), std::string::npos);
  H5Fclose(f);
  fs::remove_all(dir);
}

H5T_class_t type_class(hid_t f, const char* ds) {
  hid_t d = H5Dopen2(f, ds, H5P_DEFAULT);
  hid_t t = H5Dget_type(d);
  const H5T_class_t c = H5Tget_class(t);
  H5Tclose(t);
  H5Dclose(d);
  return c;
}

// Dimension `dim` of dataset `ds` is tied to the dimension scale `scale`.
bool attached(hid_t f, const char* ds, const char* scale, unsigned dim) {
  hid_t d = H5Dopen2(f, ds, H5P_DEFAULT);
  hid_t s = H5Dopen2(f, scale, H5P_DEFAULT);
  const bool ok = H5DSis_scale(s) > 0 && H5DSis_attached(d, s, dim) > 0;
  H5Dclose(s);
  H5Dclose(d);
  return ok;
}

// What readers need without tricks: integers as integers, dimension scales tying each curve to
// its axis and to the data set index, attributes on the datasets themselves.
TEST(ResultsH5, IntegersAndDimensionScales) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("grangas_h5ds_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  measure::MeasureParams cfg;
  cfg.r_max = 5;
  measure::Sampler s(cfg, 16.0);
  for (int d = 0; d < 3; ++d) s.add(test::wave_snapshot(2000, 16.0, 1, 0.5, 1.0, 30 + d));
  const std::string path = (dir / "results.h5").string();
  write_results_h5(path, s.results(), "", {{"n_particles", 2000}, {"collision_rate", 1.5}});
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(type_class(f, "data_sets/n_particles/per_set"), H5T_INTEGER);
  EXPECT_EQ(type_class(f, "data_sets/temperature/per_set"), H5T_FLOAT);
  EXPECT_EQ(type_class(f, "distribution/f/count"), H5T_INTEGER);
  EXPECT_EQ(type_class(f, "sonine/k"), H5T_INTEGER);
  EXPECT_EQ(type_class(f, "data_sets/data_set"), H5T_INTEGER);
  hid_t run = H5Gopen2(f, "run", H5P_DEFAULT);
  hid_t a = H5Aopen(run, "n_particles", H5P_DEFAULT);
  hid_t at = H5Aget_type(a);
  EXPECT_EQ(H5Tget_class(at), H5T_INTEGER);
  int64_t n = 0;
  H5Aread(a, H5T_NATIVE_INT64, &n);
  EXPECT_EQ(n, 2000);
  H5Tclose(at);
  H5Aclose(a);
  H5Gclose(run);
  // Format 3: the scales live in the curve group (netCDF-4 attaches only those as coordinates).
  EXPECT_TRUE(attached(f, "distribution/f/mean", "distribution/f/c", 0));
  EXPECT_TRUE(attached(f, "distribution/f/std", "distribution/f/c", 0));
  EXPECT_TRUE(attached(f, "distribution/f/count", "distribution/f/c", 0));
  EXPECT_TRUE(attached(f, "distribution/f/per_set", "distribution/f/c", 1));
  EXPECT_TRUE(attached(f, "distribution/f/per_set", "distribution/f/data_set", 0));
  EXPECT_FALSE(attached(f, "distribution/f/mean", "distribution/c", 0));
  EXPECT_TRUE(
      attached(f, "distribution/pooled_counts/per_set", "distribution/pooled_counts/row", 0));
  EXPECT_TRUE(attached(f, "sonine/orthogonality/mean", "sonine/orthogonality/k", 0));
  EXPECT_EQ(type_class(f, "sonine/orthogonality/k"), H5T_INTEGER);
  EXPECT_TRUE(attached(f, "correlation/pre/mean", "correlation/pre/r_exact", 0));
  EXPECT_TRUE(attached(f, "correlation/parallel/per_set", "correlation/parallel/r", 1));
  EXPECT_FALSE(attached(f, "correlation/parallel/mean", "correlation/r_exact", 0));
  EXPECT_TRUE(attached(f, "data_sets/temperature/mean", "data_sets/temperature/index", 0));
  EXPECT_TRUE(attached(f, "data_sets/temperature/per_set", "data_sets/temperature/index", 1));
  hid_t d = H5Dopen2(f, "correlation/parallel/mean", H5P_DEFAULT);
  EXPECT_NE(read_string_attr(d, "equation").find("Eq. 23-25"), std::string::npos);
  H5Dclose(d);
  H5Fclose(f);
  fs::remove_all(dir);
}

TEST(ResultsH5, FailureLeavesNoFile) {
  measure::ResultSet rs;
  EXPECT_THROW(write_results_h5("/nonexistent_dir_grangas/results.h5", rs, ""), std::exception);
}

}  // namespace
}  // namespace grangas
