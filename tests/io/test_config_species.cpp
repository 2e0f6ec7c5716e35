// Tests of a mixture's config: [[species]] and [[restitution_pairs]] resolve (counts from
// fractions, nu = sum N_s pi sigma_s^3 / (6 L^3), the pair table), round-trip through to_toml,
// and every bad input is one InputError line naming the key and the allowed range.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "io/config.hpp"
#include "io/config_species.hpp"

namespace grangas {
namespace {

const std::string kBinary =
    "[system]\nn_particles = 1001\nvolume_fraction = 0.1\nrestitution = 0.9\n"
    "[[species]]\nname = \"small\"\nfraction = 0.5\n"
    "[[species]]\nname = \"big\"\ndiameter = 2.0\nmass = 8.0\nfraction = 0.5\n"
    "[[restitution_pairs]]\nspecies = [\"big\", \"small\"]\nrestitution = 0.7\n";

TEST(ConfigSpecies, FractionsBecomeCountsSummingToN) {
  const Config c = parse_config(kBinary);
  ASSERT_EQ(c.species.size(), 2u);
  // 0.5 * 1001 = 500.5 each: the one left over goes to the lower index (largest remainders).
  EXPECT_EQ(c.species[0].count, 501);
  EXPECT_EQ(c.species[1].count, 500);
  EXPECT_FALSE(c.species[0].fraction.has_value());
  // nu = sum N_s pi sigma_s^3 / (6 L^3) with the counts run.
  const double l = c.system.box_length;
  EXPECT_NEAR((501 * 1.0 + 500 * 8.0) * std::numbers::pi / (6 * l * l * l), 0.1, 1e-15);
}

TEST(ConfigSpecies, CountsFixNAndTheWrittenFileParsesBackIdentically) {
  const Config c = parse_config(
      "[system]\nbox_length = 20.0\n[[species]]\nname = \"a\"\ncount = 300\n"
      "[[species]]\nname = \"b\"\ndiameter = 1.5\ncount = 100\n");
  EXPECT_EQ(c.system.n_particles, 400);
  EXPECT_NEAR(c.system.volume_fraction, (300 + 100 * 3.375) * std::numbers::pi / (6 * 8000.0),
              1e-16);
  for (const Config& x : {c, parse_config(kBinary)}) {
    const Config again = parse_config(to_toml(x));
    EXPECT_EQ(again, x);
    EXPECT_EQ(to_toml(again), to_toml(x));
  }
}

TEST(ConfigSpecies, PairTableIsSymmetricWithTheScalarAsDefault) {
  const Config c = parse_config(kBinary);
  EXPECT_EQ(restitution_table(c), (std::vector<double>{0.9, 0.7, 0.7, 0.9}));
  EXPECT_TRUE(dissipative(c));
  EXPECT_TRUE(restitution_table(parse_config("")).empty());
}

// One unit species resolves N, nu and L to the plain config's bits (sigma3 = 1 exactly).
TEST(ConfigSpecies, OneUnitSpeciesResolvesLikeThePlainGas) {
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"system.n_particles=1234"},
        {"system.volume_fraction=0.3", "system.box_length=11.5"},
        {"system.n_particles=999", "system.box_length=12.0"}}) {
    const Config plain = parse_config("", sets);
    const Config one = parse_config("[[species]]\nname = \"A\"\nfraction = 1.0\n", sets);
    EXPECT_EQ(one.system, plain.system);
    EXPECT_EQ(one.species.at(0).count, plain.system.n_particles);
  }
}

TEST(ConfigSpecies, SpeciesOverrideSetsTheNamedSpecies) {
  const Config c = parse_config(kBinary, {"species.big.mass=10", "species.small.diameter=0.5"});
  EXPECT_EQ(c.species[1].mass, 10.0);
  EXPECT_EQ(c.species[0].diameter, 0.5);
}

std::string message_of(const std::string& toml, const std::vector<std::string>& sets = {}) {
  try {
    parse_config(toml, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

struct Bad {
  std::string toml;
  std::vector<std::string> sets;
  std::string key, range;  // pieces the one line must hold
};

const std::string kTwo = "[[species]]\nname = \"a\"\nfraction = 0.5\n[[species]]\nname = \"b\"\n";

TEST(ConfigSpecies, BadInputIsOneLineNamingTheKey) {
  const Bad cases[] = {
      {kTwo + "fraction = 0.5\n[[species]]\nname = \"a\"\nfraction = 0.1\n",
       {},
       "species[2].name = \"a\" repeats species[0].name",
       "unique"},
      {kTwo + "fraction = 0.4\n", {}, "fractions sum to 0.9", "must sum to 1"},
      {"[[species]]\nname = \"a\"\ncount = 10\n[[species]]\nname = \"b\"\ncount = 20\n",
       {"system.n_particles=40"},
       "system.n_particles = 40",
       "counts sum to 30"},
      {kTwo + "fraction = 0.5\ndiameter = 0.0\n", {}, "species[1].diameter = 0", "> 0"},
      {kTwo + "fraction = 0.5\ndiameter = -1.0\n", {}, "species[1].diameter = -1", "> 0"},
      {kTwo + "fraction = 0.5\nmass = nan\n", {}, "species[1].mass = nan", "> 0"},
      {kTwo + "fraction = 0.5\nmass = inf\n", {}, "species[1].mass = inf", "> 0"},
      {kTwo + "fraction = 0.5\ndiameter = 10.5\n", {}, "size ratio 10.5", "maximum 10"},
      {kTwo + "fraction = 0.5\n[[restitution_pairs]]\nspecies = [\"a\", \"b\"]\n"
              "restitution = 1.2\n",
       {},
       "restitution_pairs[0].restitution = 1.2",
       "[0, 1]"},
      {kTwo + "fraction = 0.5\n[[restitution_pairs]]\nspecies = [\"a\", \"b\"]\n"
              "restitution = -0.1\n",
       {},
       "restitution_pairs[0].restitution = -0.1",
       "[0, 1]"},
      {kTwo + "fraction = 0.5\n[[restitution_pairs]]\nspecies = [\"a\", \"b\"]\nrestitution = "
              "0.8\n[[restitution_pairs]]\nspecies = [\"b\", \"a\"]\nrestitution = 0.7\n",
       {},
       "restitution_pairs[1].restitution = 0.7",
       "give each pair once"},
      {kTwo + "fraction = 0.5\n[[restitution_pairs]]\nspecies = [\"a\", \"c\"]\n"
              "restitution = 0.8\n",
       {},
       "restitution_pairs[0].species names \"c\"",
       "not a [[species]] name"},
      {kTwo + "fraction = 0.5\n[[restitution_pairs]]\nspecies = [\"a\", \"b\"]\n",
       {},
       "restitution_pairs[0].restitution is required",
       "[0, 1]"},
      // nu = N pi <sigma^3> / (6 L^3) with <sigma^3> = 4.5: 0.6 at this N and L, no fluid.
      {kTwo + "fraction = 0.5\ndiameter = 2.0\n",
       {"system.n_particles=1000", "system.box_length=15.0"},
       "system.volume_fraction = 0.69",
       "(0, 0.49]"},
      {kTwo + "count = 5\n", {}, "species[1].count is given", "every species a fraction"},
      {kTwo, {}, "species[1] must give exactly one of count and fraction", "count"},
      {"[[species]]\nname = \"a b\"\nfraction = 1.0\n",
       {},
       "species[0].name = \"a b\"",
       "letters, digits"},
      {"[[species]]\nname = \"a\"\nfraction = 1.0\nsize = 2\n",
       {},
       "unknown key 'species[0].size'",
       "diameter"},
      {"[[restitution_pairs]]\nspecies = [\"a\", \"a\"]\nrestitution = 0.5\n",
       {},
       "restitution_pairs[0]",
       "needs [[species]]"},
      {"species = 3\n", {}, "'species' must be an array of tables", "[[species]]"},
      {kTwo + "fraction = 0.5\n",
       {"species.c.mass=2"},
       "no [[species]] table has name = \"c\"",
       "species.c.mass"},
      {"[[species]]\nname = \"a\"\nfraction = 0.9999\n[[species]]\nname = \"b\"\n"
       "fraction = 0.0001\n",
       {"system.n_particles=1000"},
       "species[1].fraction = 0.0001",
       ">= 1/N"},
      {kTwo + "fraction = 0.5\ndiameter = 5.0\n",
       {"system.n_particles=20"},
       "system.box_length",
       "3 largest diameters"},
      {kTwo + "fraction = 0.5\n",
       {"run.protocol=cooling", "forcing.kind=none", "system.restitution=1"},
       "every [[restitution_pairs]] restitution = 1",
       "e < 1"},
  };
  for (const Bad& b : cases) {
    const std::string msg = message_of(b.toml, b.sets);
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find(b.key), std::string::npos) << b.toml << "\n -> " << msg;
    EXPECT_NE(msg.find(b.range), std::string::npos) << b.toml << "\n -> " << msg;
  }
}

}  // namespace
}  // namespace grangas
