// Tests that every bad key or value is an InputError with one line naming the key and the range.
#include <gtest/gtest.h>
#include <unistd.h>

#include <ostream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "io/config.hpp"

namespace grangas {
namespace {

struct BadCase {
  std::string toml;                    // config text
  std::vector<std::string> overrides;  // --set items
  std::string must_contain;            // the key, and a piece of the allowed range
  std::string range;
  friend void PrintTo(const BadCase& c, std::ostream* os) {
    *os << "toml=\"" << c.toml << "\" sets=";
    for (const std::string& o : c.overrides) *os << o << " ";
  }
};

std::string message_of(const BadCase& c) {
  try {
    parse_config(c.toml, c.overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

class ConfigErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(ConfigErrors, OneLineNamingTheKeyAndRange) {
  const std::string msg = message_of(GetParam());
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_NE(msg.find(GetParam().must_contain), std::string::npos) << msg;
  EXPECT_NE(msg.find(GetParam().range), std::string::npos) << msg;
}

const BadCase kCases[] = {
    {"[system]\nrestitution = 1.5\n", {}, "system.restitution = 1.5", "[0, 1]"},
    {"", {"system.restitution=-0.1"}, "system.restitution", "[0, 1]"},
    {"[system]\nrestitution = nan\n", {}, "system.restitution", "[0, 1]"},
    {"[system]\nrestitution = \"high\"\n", {}, "system.restitution = \"high\"", "[0, 1]"},
    {"[system]\nrestitutoin = 0.5\n",
     {},
     "unknown key 'system.restitutoin'",
     "n_particles, volume_fraction, box_length, restitution"},
    {"[sistem]\n", {}, "unknown table 'sistem'", "system, forcing, run"},
    {"x = 1\n", {}, "'x'", "allowed tables"},
    {"system = 3\n", {}, "'system' must be a table", "integer"},
    {"", {"system.volume_fraction=0.8"}, "system.volume_fraction = 0.8", "(0, 0.49]"},
    {"", {"system.volume_fraction=0"}, "system.volume_fraction = 0", "(0, 0.49]"},
    {"", {"system.n_particles=1000", "system.box_length=5"}, "system.volume_fraction", "(0, 0.49]"},
    {"", {"system.n_particles=-5"}, "system.n_particles = -5", "integer >= 2"},
    {"", {"system.n_particles=1.5"}, "system.n_particles = 1.5", "integer >= 2"},
    {"", {"system.n_particles=1000000000"}, "system.n_particles", "maximum"},
    {"", {"system.n_particles=4"}, "system.box_length", "minimum 3"},
    {"", {"system.box_length=2"}, "system.box_length = 2", "minimum 3"},
    {"", {"system.volume_fraction=0.001", "system.box_length=3"}, "system.n_particles", ">= 2"},
    {"",
     {"system.n_particles=1000", "system.volume_fraction=0.3", "system.box_length=20"},
     "system.n_particles = 1000, system.volume_fraction = 0.3 and system.box_length = 20",
     "<= 0.5"},
    {"", {"forcing.kind=sinusoidal"}, "forcing.kind = \"sinusoidal\"", "white_noise, none"},
    {"", {"forcing.kind=3"}, "forcing.kind = 3", "white_noise, none"},
    {"", {"forcing.temperature=0"}, "forcing.temperature = 0", "[1e-100, 1e+100]"},
    {"", {"forcing.temperature=inf"}, "forcing.temperature = inf", "[1e-100, 1e+100]"},
    {"", {"forcing.temperature=1e-300"}, "forcing.temperature = 1e-300", "[1e-100, 1e+100]"},
    {"", {"forcing.temperature=1e300"}, "forcing.temperature = 1e+300", "[1e-100, 1e+100]"},
    {"", {"forcing.strength=-1"}, "forcing.strength = -1", ">= 0"},
    {"", {"forcing.kick_interval=0"}, "forcing.kick_interval = 0", "(0, 0.2]"},
    {"", {"forcing.kick_interval=0.25"}, "forcing.kick_interval = 0.25", "1/(5 nu_coll)"},
    {"", {"forcing.kicked=3"}, "forcing.kicked = 3", "even integer in [2, 4000]"},
    {"", {"forcing.kicked=4002"}, "forcing.kicked = 4002", "[2, 4000]"},
    {"", {"forcing.kicked=-2"}, "forcing.kicked = -2", "[2, 4000]"},
    {"", {"forcing.refine=1"}, "forcing.refine = 1", "true or false"},
    {"", {"run.seed=-1"}, "run.seed = -1", ">= 0"},
    {"", {"run.equilibration=-1"}, "run.equilibration = -1", ">= 0"},
    {"", {"run.data_sets=1"}, "run.data_sets = 1", ">= 2"},
    {"",
     {"run.data_set_interval=3"},
     "run.data_set_interval = 3",
     "minimum 5 mean collision times"},
    {"", {"run.drift_tolerance=0"}, "run.drift_tolerance = 0", "(0, 1]"},
    {"", {"engine.collapse_guard=0.5"}, "engine.collapse_guard = 0.5", "[0, 0.01]"},
    {"", {"measure.speed_bin=0"}, "measure.speed_bin = 0", "[0.001, 1]"},
    {"", {"measure.speed_max=100"}, "measure.speed_max = 100", "[1, 50]"},
    {"", {"measure.sonine_order=1"}, "measure.sonine_order = 1", "[2, 12]"},
    {"", {"measure.sonine_order=13"}, "measure.sonine_order = 13", "[2, 12]"},
    {"", {"measure.tail_window=[4,2]"}, "measure.tail_window = [4, 2]", "lo < hi"},
    {"", {"measure.tail_window=[2,7]"}, "measure.tail_window = [2, 7]", "speed_max = 6"},
    {"", {"measure.tail_window=[2]"}, "measure.tail_window = [2]", "pair"},
    {"", {"measure.tail_window=2"}, "measure.tail_window = 2", "pair"},
    {"", {"measure.speed_max=1.5"}, "measure.tail_window = [2, 1.5]", "set it explicitly"},
    {"", {"measure.power_law_window=[2,20]"}, "measure.power_law_window = [2, 20]", "r_max"},
    {"", {"measure.power_law_window=[0.5,5]"}, "measure.power_law_window", "1 <= lo"},
    {"", {"measure.shell_width=1"}, "measure.shell_width = 1", "[0.001, 0.5]"},
    {"", {"measure.r_max=50"}, "measure.r_max = 50", "L/2"},
    {"", {"measure.r_max=-1"}, "measure.r_max = -1", ">= 0"},
    {"", {"measure.exact_range=0.5"}, "measure.exact_range = 0.5", ">= 1"},
    {"", {"measure.fft_spacing=0.01"}, "measure.fft_spacing = 0.01", "[0.05, 1]"},
    {"", {"measure.threads=0"}, "measure.threads = 0", "[1, 256]"},
    {"", {"output.checkpoint_seconds=0"}, "output.checkpoint_seconds = 0", "> 0"},
    {"", {"output.progress_seconds=-1"}, "output.progress_seconds = -1", "> 0"},
    {"[system]\nrestitution = 0.5\nn_particles = = 3\n", {}, "line 3", "TOML syntax error"},
    {"", {"restitution=0.5"}, "--set 'restitution=0.5'", "table.key=value"},
    {"", {"system.restitution"}, "--set 'system.restitution'", "table.key=value"},
    {"", {"system.restitution.x=1"}, "--set", "table.key=value"},
    {"", {"sistem.restitution=1"}, "unknown table 'sistem'", "allowed tables"},
    {"", {"system.foo=1"}, "unknown key 'system.foo'", "allowed keys in [system]"},
};

INSTANTIATE_TEST_SUITE_P(All, ConfigErrors, ::testing::ValuesIn(kCases));

TEST(ConfigFile, MissingFileNamesThePath) {
  try {
    load_config_file("/nonexistent/dir/grangas.toml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/grangas.toml"), std::string::npos);
  }
}

TEST(ConfigFile, SyntaxErrorNamesFileAndLine) {
  const std::string path =
      ::testing::TempDir() + "grangas_bad_syntax_" + std::to_string(::getpid()) + ".toml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("[run]\nseed = 1\n\nseed = 2\n", f);  // duplicate key on line 4
  std::fclose(f);
  try {
    load_config_file(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("line 4"), std::string::npos) << msg;
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace grangas
