// tests/dsmc/test_dsmc_mixture_long.cpp — (label long) the DSMC of binary mixtures against the
// Maxwellian-approximation theory over the grid e = 0.9, 0.8 x mass ratio 4, 10 (x = 1/2, equal
// sizes), free cooling and heated; prints the check table of docs/mixtures.md. About 3 CPU-min:
//   cd build && ctest -L long -R DsmcMixtureLong --output-on-failure
#include <gtest/gtest.h>

#include <cstdio>

#include "dsmc/dsmc_mixture_runs.hpp"

namespace grangas::dsmc {
namespace {

// N = 10000 and 200 data sets 5 tau apart: se of T_B/T ~ 6e-4 (se_r ~ 0.002 on r = T_B/T_A).
// Bound: 3 se_r plus the theory's accuracy, 2 % of r (test_dsmc_mixture.cpp, kTheoryAccuracy).
TEST(DsmcMixtureLong, GridAgainstTheory) {
  for (const bool heated : {false, true})
    for (const double e : {0.9, 0.8})
      for (const double mr : {4.0, 10.0}) {
        const nlohmann::json j = testing::run_binary(e, mr, heated, 10000, 200, 3);
        const auto& g = j["species"][1]["temperature_ratio"];
        const double m = g["mean"].get<double>(), t = g["theory"].get<double>();
        const double r = m / (2 - m), se = 2 * g["se"].get<double>() / ((2 - m) * (2 - m));
        const double rt = t / (2 - t);
        std::printf(
            "| %s | %.1f | %.0f | %.4f ± %.4f | %.4f | %+.2f %% | %.4f ± %.4f | %.4f ± %.4f |\n",
            heated ? "heated" : "cooling", e, mr, r, se, rt, 100 * (r / rt - 1),
            j["species"][0]["a2"]["mean"].get<double>(), j["species"][0]["a2"]["se"].get<double>(),
            j["species"][1]["a2"]["mean"].get<double>(), j["species"][1]["a2"]["se"].get<double>());
        EXPECT_NEAR(r, rt, 3 * se + 0.02 * rt) << (heated ? "heated" : "cooling") << e << mr;
      }
}

}  // namespace
}  // namespace grangas::dsmc
