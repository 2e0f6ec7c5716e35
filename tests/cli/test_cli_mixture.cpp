// `grangas run` of a mixture end to end: equipartition at e = 1 for unequal masses, K identical
// unit species equal to the one-species gas bit for bit, and bad [[species]] input refused
// with one line and exit code 2 before anything is written.
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace grangas_cli_test {
namespace {

class CliMixture : public Cli {
 protected:
  nlohmann::json summary(const fs::path& out) const {
    return nlohmann::json::parse(slurp(out / "summary.json"));
  }
};

const std::string kSmall = "[measure]\ncorrelations = false\n[output]\nprogress_seconds = 1000.0\n";

// An elastic gas of masses 1 and 10 (equal sizes and counts, nu = 0.1, N = 400): every species
// at the one T. The start gives both species the same T, but a collision rule that were not
// the reduced-mass one (e.g. the unit-mass rule) would drive them to equal <v^2> instead,
// T_heavy / T = 20/11, within the 20 equilibration collisions per particle (the temperatures
// relax in a few). Tolerance: T_s of one data set scatters by sqrt(2 / (3 N_s)) = 5.2 %
// relative (N_s = 200 Maxwellian speeds); the blocking standard error of the mean over 30 data
// sets is then ~1 %, and 4 se bounds a Gaussian error with probability 1 - 6e-5.
TEST_F(CliMixture, EqualTemperaturesAtEOneForMasses1And10) {
  write(dir_ / "m.toml",
        "[system]\nn_particles = 400\nvolume_fraction = 0.1\nrestitution = 1.0\n"
        "[forcing]\nkind = \"none\"\n"
        "[run]\nequilibration = 20.0\ndata_sets = 30\ndata_set_interval = 5.0\n" +
            kSmall +
            "[[species]]\nname = \"light\"\nfraction = 0.5\n"
            "[[species]]\nname = \"heavy\"\nmass = 10.0\nfraction = 0.5\n");
  const Result r = run({"run", (dir_ / "m.toml").string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json s = summary(dir_ / "out");
  for (const char* name : {"light", "heavy"}) {
    const nlohmann::json& ratio = s["species"][name]["temperature_ratio"];
    const double mean = ratio["mean"], se = ratio["se"];
    EXPECT_GT(se, 0.0) << name;
    EXPECT_LT(se, 0.03) << name;  // the test can resolve a 20/11 or even a 10 % error
    EXPECT_LE(std::abs(mean - 1.0), 4 * se) << name << ": T_s/T = " << mean << " +- " << se;
    EXPECT_EQ(s["species"][name]["theory"]["temperature_ratio_cooling"], 1.0);
  }
  EXPECT_EQ(s["species"]["heavy"]["mass"], 10.0);
  EXPECT_EQ(s["species"]["heavy"]["count"], 200);
  // The results file holds a group per species.
  EXPECT_NE(slurp(dir_ / "out" / "results.h5").find("temperature_ratio"), std::string::npos);
}

// The plain gas, one unit species and three identical unit species: the same numbers bit for
// bit (the species path reduces exactly at sigma = m = 1, the plan is the monodisperse one).
TEST_F(CliMixture, IdenticalUnitSpeciesAreTheOneSpeciesGasBitForBit) {
  const std::string base =
      "[system]\nn_particles = 300\nvolume_fraction = 0.2\nrestitution = 0.7\n"
      "[run]\nequilibration = 10.0\ndata_sets = 4\ndata_set_interval = 5.0\n" +
      kSmall;
  write(dir_ / "plain.toml", base);
  write(dir_ / "one.toml", base + "[[species]]\nname = \"A\"\nfraction = 1.0\n");
  write(dir_ / "three.toml", base +
                                 "[[species]]\nname = \"A\"\ncount = 100\n"
                                 "[[species]]\nname = \"B\"\ncount = 150\n"
                                 "[[species]]\nname = \"C\"\ncount = 50\n"
                                 "[[restitution_pairs]]\nspecies = [\"A\", \"C\"]\n"
                                 "restitution = 0.7\n");
  std::vector<nlohmann::json> got;
  for (const char* name : {"plain", "one", "three"}) {
    const fs::path out = dir_ / (std::string(name) + "_out");
    const Result r =
        run({"run", (dir_ / (std::string(name) + ".toml")).string(), "--out", out.string()});
    ASSERT_EQ(r.code, 0) << name << ": " << r.err;
    got.push_back(summary(out));
  }
  for (size_t k = 1; k < got.size(); ++k) {
    for (const char* key : {"temperature", "pressure", "collision_frequency", "sonine"})
      EXPECT_EQ(got[k][key].dump(), got[0][key].dump()) << k << " " << key;
    EXPECT_EQ(got[k]["events"]["collisions"], got[0]["events"]["collisions"]);
    EXPECT_EQ(got[k]["noise_strength"], got[0]["noise_strength"]);
  }
  EXPECT_TRUE(got[2].contains("species"));
  EXPECT_FALSE(got[0].contains("species"));
}

// Replicas pool the species' data sets; free cooling takes a mixture (elastic start for every
// pair, then the pair table).
TEST_F(CliMixture, ReplicasAndFreeCoolingTakeTheMixture) {
  const std::string species =
      "[[species]]\nname = \"a\"\nfraction = 0.5\n"
      "[[species]]\nname = \"b\"\ndiameter = 1.5\nmass = 3.0\nfraction = 0.5\n";
  write(dir_ / "rep.toml",
        "[system]\nn_particles = 200\nvolume_fraction = 0.1\nrestitution = 0.8\n"
        "[run]\nequilibration = 10.0\ndata_sets = 6\ndata_set_interval = 5.0\nreplicas = 2\n" +
            kSmall + species);
  Result r = run({"run", (dir_ / "rep.toml").string(), "--out", (dir_ / "rep").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json s = summary(dir_ / "rep");
  EXPECT_EQ(s["samples"], 6);
  EXPECT_TRUE(s["species"]["b"]["temperature_ratio"]["se"].is_number()) << s["species"].dump();
  EXPECT_GT(s["species"]["b"]["energy_injected_rate"].get<double>(), 0.0);
  write(dir_ / "cool.toml",
        "[system]\nn_particles = 200\nvolume_fraction = 0.1\nrestitution = 0.8\n"
        "[forcing]\nkind = \"none\"\n[run]\nprotocol = \"cooling\"\nequilibration = 5.0\n"
        "cooling_collisions = 5.0\ncooling_samples = 4\n" +
            kSmall + species);
  r = run({"run", (dir_ / "cool.toml").string(), "--out", (dir_ / "cool").string()});
  EXPECT_EQ(r.code, 0) << r.err;
}

// Each bad input: exit code 2, one line naming the key, no run directory.
TEST_F(CliMixture, BadSpeciesAreRefusedBeforeAnythingIsWritten) {
  const std::string two = "[[species]]\nname = \"a\"\nfraction = 0.5\n[[species]]\nname = ";
  const std::pair<std::string, std::string> cases[] = {
      {two + "\"a\"\nfraction = 0.5\n", "repeats species[0].name"},
      {two + "\"b\"\nfraction = 0.4\n", "fractions sum to 0.9"},
      {two + "\"b\"\nfraction = 0.5\nmass = 0.0\n", "species[1].mass = 0"},
      {two + "\"b\"\nfraction = 0.5\ndiameter = 11.0\n", "size ratio 11"},
      {two + "\"b\"\nfraction = 0.5\n[[restitution_pairs]]\nspecies = [\"a\", \"b\"]\n"
             "restitution = 2.0\n",
       "restitution_pairs[0].restitution = 2"},
      {two + "\"b\"\nfraction = 0.5\n[[restitution_pairs]]\nspecies = [\"a\", \"b\"]\n"
             "restitution = 0.5\n[[restitution_pairs]]\nspecies = [\"b\", \"a\"]\n"
             "restitution = 0.6\n",
       "give each pair once"},
      // <sigma^3> = 4.5 of sigma 1 and 2: the fcc lattice spaced for sigma = 2 holds
      // nu <= 0.74 * 4.5 / 8 = 0.42, so 0.45 (a fluid) is refused by the lattice start.
      {"[system]\nvolume_fraction = 0.45\n" + two + "\"b\"\nfraction = 0.5\ndiameter = 2.0\n",
       "lattice start"},
  };
  for (const auto& [text, key] : cases) {
    write(dir_ / "bad.toml", text);
    const Result r = run({"run", (dir_ / "bad.toml").string(), "--out", (dir_ / "out").string()});
    EXPECT_EQ(r.code, 2) << text;
    EXPECT_NE(r.err.find(key), std::string::npos) << text << "\n -> " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << text;
  }
}

}  // namespace
}  // namespace grangas_cli_test
