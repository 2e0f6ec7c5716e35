// Tests of parse_config: defaults, N/nu/L resolution, overrides and the to_toml round trip.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/errors.hpp"
#include "io/config.hpp"
#include "io/config_json.hpp"

namespace grangas {
namespace {

constexpr double kPi = std::numbers::pi;

void expect_round_trip(const Config& c) {
  const std::string text = to_toml(c);
  const Config again = parse_config(text);
  EXPECT_TRUE(again == c) << text;
  EXPECT_EQ(to_toml(again), text);
}

TEST(ConfigParse, EmptyTextGivesResolvedDefaults) {
  const Config c = parse_config("");
  EXPECT_EQ(c.system.n_particles, 4000);
  EXPECT_DOUBLE_EQ(c.system.volume_fraction, 0.214);
  EXPECT_DOUBLE_EQ(c.system.box_length, std::cbrt(4000 * kPi / (6 * 0.214)));
  EXPECT_EQ(c.forcing.kind, "white_noise");
  EXPECT_FALSE(c.forcing.strength.has_value());
  EXPECT_EQ(c.forcing.kicked, 4000);
  EXPECT_DOUBLE_EQ(c.measure.r_max, c.system.box_length / 2);  // L/2 < 30
  // The default power-law window [2, 20] is clipped to this small box.
  EXPECT_EQ(c.measure.power_law_window, (std::vector<double>{2.0, c.measure.r_max}));
  EXPECT_EQ(c.measure.tail_window, (std::vector<double>{2.0, 4.0}));
  expect_round_trip(c);
}

TEST(ConfigParse, NAndBoxLengthFixVolumeFraction) {
  const Config c = parse_config("[system]\nn_particles = 1000\nbox_length = 20\n");
  EXPECT_EQ(c.system.n_particles, 1000);
  EXPECT_DOUBLE_EQ(c.system.box_length, 20);
  EXPECT_DOUBLE_EQ(c.system.volume_fraction, 1000 * kPi / (6 * 8000.0));
  expect_round_trip(c);
}

TEST(ConfigParse, VolumeFractionAndBoxLengthFixN) {
  const Config c = parse_config("[system]\nvolume_fraction = 0.1\nbox_length = 30\n");
  EXPECT_EQ(c.system.n_particles, std::llround(6 * 0.1 * 27000 / kPi));
  EXPECT_DOUBLE_EQ(c.system.volume_fraction, 0.1);
  EXPECT_DOUBLE_EQ(c.system.box_length, 30);
  expect_round_trip(c);
}

TEST(ConfigParse, LoneKeysUseTheDefaults) {
  const Config n_only = parse_config("", {"system.n_particles=500"});
  EXPECT_DOUBLE_EQ(n_only.system.volume_fraction, 0.214);
  EXPECT_DOUBLE_EQ(n_only.system.box_length, std::cbrt(500 * kPi / (6 * 0.214)));
  const Config nu_only = parse_config("", {"system.volume_fraction=0.0429"});
  EXPECT_EQ(nu_only.system.n_particles, 4000);
  const Config l_only = parse_config("", {"system.box_length=12"});
  EXPECT_DOUBLE_EQ(l_only.system.volume_fraction, 0.214);
  EXPECT_EQ(l_only.system.n_particles, std::llround(6 * 0.214 * 1728 / kPi));
  for (const Config& c : {n_only, nu_only, l_only}) expect_round_trip(c);
}

TEST(ConfigParse, AllThreeMayBeGivenWhenTheyAgree) {
  // 6 nu L^3 / pi = 1000.3 for this nu: within half a particle of N = 1000.
  const double nu = 1000.3 * kPi / (6 * 8000.0);
  const Config c = parse_config(
      fmt::format("[system]\nn_particles = 1000\nvolume_fraction = {}\nbox_length = 20\n", nu));
  EXPECT_EQ(c.system.n_particles, 1000);
  EXPECT_DOUBLE_EQ(c.system.volume_fraction, nu);  // kept as given
  expect_round_trip(c);
  const double far = 1000.6 * kPi / (6 * 8000.0);
  EXPECT_THROW(parse_config(fmt::format(
                   "[system]\nn_particles = 1000\nvolume_fraction = {}\nbox_length = 20\n", far)),
               InputError);
}

TEST(ConfigParse, KickedZeroMeansAllPairs) {
  EXPECT_EQ(parse_config("", {"system.n_particles=1001"}).forcing.kicked, 1000);
  EXPECT_EQ(parse_config("", {"system.n_particles=1000"}).forcing.kicked, 1000);
  EXPECT_EQ(parse_config("", {"forcing.kicked=10"}).forcing.kicked, 10);
}

TEST(ConfigParse, OverridesAreTomlValuesOrBareStrings) {
  const Config c = parse_config("[forcing]\nkind = \"white_noise\"\n",
                                {"measure.tail_window=[2.5,4]", "forcing.kind=none",
                                 "forcing.strength=2", "run.seed=7", "output.snapshots=true"});
  EXPECT_EQ(c.measure.tail_window, (std::vector<double>{2.5, 4.0}));
  EXPECT_EQ(c.forcing.kind, "none");
  EXPECT_EQ(parse_config("", {" forcing.kind = none "}).forcing.kind, "none");
  EXPECT_EQ(c.forcing.strength, 2.0);
  EXPECT_EQ(c.run.seed, 7u);
  EXPECT_TRUE(c.output.snapshots);
  expect_round_trip(c);
}

TEST(ConfigParse, LaterOverridesWinAndBeatTheFile) {
  const Config c = parse_config("[system]\nrestitution = 0.9\n",
                                {"system.restitution=0.7", "system.restitution = 0.8"});
  EXPECT_DOUBLE_EQ(c.system.restitution, 0.8);
}

TEST(ConfigParse, AnOverrideCountsAsAnExplicitTrioKey) {
  const Config c = parse_config("[system]\nn_particles = 1000\n", {"system.box_length=20"});
  EXPECT_DOUBLE_EQ(c.system.volume_fraction, 1000 * kPi / (6 * 8000.0));
}

TEST(ConfigParse, IntegralFloatsAreAcceptedAsIntegers) {
  EXPECT_EQ(parse_config("", {"system.n_particles=1e4"}).system.n_particles, 10000);
  EXPECT_EQ(parse_config("", {"run.data_sets=20.0"}).run.data_sets, 20);
}

TEST(ConfigParse, IntegersAreAcceptedAsFloats) {
  const Config c = parse_config("[system]\nrestitution = 1\n[run]\nequilibration = 0\n");
  EXPECT_DOUBLE_EQ(c.system.restitution, 1.0);
  EXPECT_DOUBLE_EQ(c.run.equilibration, 0.0);
}

TEST(ConfigParse, GivenWindowsAndRMaxAreKept) {
  const Config c = parse_config(
      "[system]\nn_particles = 100000\n[measure]\nr_max = 25\npower_law_window = [3, 15]\n");
  EXPECT_DOUBLE_EQ(c.measure.r_max, 25);
  EXPECT_EQ(c.measure.power_law_window, (std::vector<double>{3.0, 15.0}));
  expect_round_trip(c);
  // A big box: r_max = 30 and the default window fits unclipped.
  const Config big = parse_config("[system]\nn_particles = 100000\n");
  EXPECT_DOUBLE_EQ(big.measure.r_max, 30);
  EXPECT_EQ(big.measure.power_law_window, (std::vector<double>{2.0, 20.0}));
}

TEST(ConfigParse, EveryKeyRoundTrips) {
  const Config c = parse_config(R"(
[system]
n_particles = 2001
volume_fraction = 0.0429
restitution = 0.123456789
[forcing]
kind = "none"
temperature = 2.5
strength = 0.3
kick_interval = 0.05
kicked = 600
refine = false
[run]
seed = 123456789012
equilibration = 12.5
data_sets = 7
data_set_interval = 5
drift_tolerance = 0.1
[engine]
collapse_guard = 0
check_overlaps = true
[measure]
speed_bin = 0.05
speed_max = 5
sonine_order = 12
tail_window = [1.5, 3.25]
shell_width = 0.5
r_max = 4.5
power_law_window = [1, 4]
correlations = false
exact_range = 3.5
fft_spacing = 0.25
threads = 1
[output]
snapshots = true
checkpoint_seconds = 1e4
progress_seconds = 0.5
)");
  EXPECT_EQ(c.forcing.kicked, 600);
  EXPECT_EQ(c.run.seed, 123456789012u);
  expect_round_trip(c);
}

TEST(ConfigParse, RandomStatePointsRoundTripBitForBit) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> nu(0.01, 0.49), e(0.0, 1.0), u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const auto n = static_cast<long long>(1000 + 200000 * u(rng));
    std::vector<std::string> sets = {fmt::format("system.restitution={}", e(rng))};
    if (i % 2 == 0) {
      sets.push_back(fmt::format("system.n_particles={}", n));
      sets.push_back(fmt::format("system.volume_fraction={}", nu(rng)));
    } else {
      sets.push_back(fmt::format("system.volume_fraction={}", nu(rng)));
      sets.push_back(fmt::format("system.box_length={}", 20 + 40 * u(rng)));
    }
    expect_round_trip(parse_config("", sets));
  }
}

TEST(ConfigParse, LoadConfigFileReadsAFile) {
  const std::string path =
      ::testing::TempDir() + "grangas_config_test_" + std::to_string(::getpid()) + ".toml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("[system]\nrestitution = 0.75\n", f);
    std::fclose(f);
  }
  EXPECT_DOUBLE_EQ(load_config_file(path).system.restitution, 0.75);
  EXPECT_DOUBLE_EQ(load_config_file(path, {"system.restitution=0.5"}).system.restitution, 0.5);
  std::remove(path.c_str());
}

// A run from system.initial may repeat the nu of the run that wrote the file: that run's box
// was L = cbrt(N pi / (6 nu)), and nu recomputed from the stored L differs by a few ulp
// (0.2 came back as 0.20000000000000018 and was refused). A nu 1e-12 away is another one.
TEST(ConfigParse, TheVolumeFractionOfAnInitialFileMayBeRepeated) {
  const std::string path =
      ::testing::TempDir() + "grangas_initial_nu_" + std::to_string(::getpid()) + ".xyz";
  constexpr int kSide = 4, kN = kSide * kSide * kSide;
  int differs = 0;
  for (const double nu : {0.2, 0.214, 0.1, 0.3, 0.05, 0.15, 0.25, 0.123}) {
    const double l = std::cbrt(kN * kPi / (6.0 * nu));  // as resolve_system does
    const double back = kN * kPi / (6.0 * l * l * l);
    differs += back != nu;
    std::string text = fmt::format(
        "{}\nLattice=\"{:.17g} 0 0 0 {:.17g} 0 0 0 {:.17g}\" "
        "Properties=species:S:1:pos:R:3:velo:R:3 pbc=\"T T T\"\n",
        kN, l, l, l);
    for (int i = 0; i < kN; ++i)
      text += fmt::format("X {} {} {} 0.1 -0.1 {}\n", (i % kSide + 0.5) * l / kSide,
                          (i / kSide % kSide + 0.5) * l / kSide,
                          (i / kSide / kSide + 0.5) * l / kSide, 0.001 * i);
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text.c_str(), f);
    std::fclose(f);
    const std::string initial = "system.initial=\"" + path + "\"";
    EXPECT_NO_THROW(parse_config("", {initial, fmt::format("system.volume_fraction={:.17g}", nu)}))
        << nu << " came back as " << fmt::format("{:.17g}", back);
    EXPECT_THROW(parse_config("", {initial, fmt::format("system.volume_fraction={:.17g}",
                                                        nu * (1 + 1e-12))}),
                 InputError);
  }
  EXPECT_GT(differs, 0) << "no nu differs after the round trip: the test checks nothing";
  std::remove(path.c_str());
}

// Trips when someone adds a field to a config struct: declare its key in io/config_schema.hpp
// (the reader, to_toml and config_json follow) and in docs/config.md, then update the sizes.
TEST(ConfigSchema, EveryFieldIsKnownToTheParser) {
  EXPECT_EQ(sizeof(SystemConfig), 32u + sizeof(std::string));  // + initial
  EXPECT_EQ(sizeof(ForcingConfig), 80u);
  EXPECT_EQ(sizeof(RunConfig), 64u + sizeof(std::string));     // + protocol, cooling_*
  EXPECT_EQ(sizeof(EngineConfig), 24u + sizeof(std::string));  // + collapse_model
  EXPECT_EQ(sizeof(MeasureConfig), 120u);
  EXPECT_EQ(sizeof(OutputConfig), 24u + sizeof(std::string));
}

TEST(ConfigJson, HasEveryTableAndNullStrength) {
  const nlohmann::json j = config_json(parse_config(""));
  for (const char* t : {"system", "forcing", "run", "engine", "measure", "output"}) {
    EXPECT_TRUE(j.contains(t)) << t;
  }
  EXPECT_TRUE(j["forcing"]["strength"].is_null());
  EXPECT_EQ(j["system"]["n_particles"], 4000);
  EXPECT_EQ(config_json(parse_config("", {"forcing.strength=1.5"}))["forcing"]["strength"], 1.5);
}

}  // namespace
}  // namespace grangas
