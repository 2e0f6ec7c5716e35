// The mixture theory (theory/mixture.hpp) against values computed by hand: an independent
// script written from the energy balance of one collision (docs/mixtures.md's derivation,
// dE_s/dt in the form (T_s - T_t)/(M a) + mu_ts (1 - e)/2, not the Garzo-Dufty bracket the
// code uses; the ratios found by bisection on T_1/T_2), and the exact limits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "theory/enskog.hpp"
#include "theory/mixture.hpp"

namespace grangas::theory {
namespace {

MixtureState binary(double d2, double m2, double e, double nu) {
  return {{{1.0, 1.0, 0.5}, {d2, m2, 0.5}}, {e, e, e, e}, nu};
}

// Equal sizes, mass ratio 4, e = 0.8, nu = 0.1: n_s = 0.0954930, chi = 1.3031550 (CS value,
// equal sizes), zeta at T_s = 1: 0.2397921, 0.0864162; free cooling T_s/T = 0.8542742,
// 1.1457258 (the heavy species hotter); equal-force heating 1.0332923, 0.9667077.
TEST(MixtureTheory, EqualSizesMassRatioFourByHand) {
  const MixtureState m = binary(1.0, 4.0, 0.8, 0.1);
  const auto n = number_densities(m);
  EXPECT_NEAR(n[0], 0.09549296585513722, 1e-14);
  const auto chi = bmcsl_contact_values(m);
  for (double c : chi) EXPECT_NEAR(c, 1.3031550068587106, 1e-13);
  EXPECT_NEAR(chi[0], theory::chi(0.1), 1e-13);  // one size: Carnahan-Starling
  const auto z = cooling_rates(m, {1.0, 1.0});
  EXPECT_NEAR(z[0], 0.23979205303870058, 1e-13);
  EXPECT_NEAR(z[1], 0.08641616656191556, 1e-13);
  const auto cool = cooling_temperature_ratios(m);
  EXPECT_NEAR(cool[0], 0.8542741787626719, 1e-9);
  EXPECT_NEAR(cool[1], 1.1457258212373282, 1e-9);
  const auto heat = heated_temperature_ratios(m);
  EXPECT_NEAR(heat[0], 1.0332923287424725, 1e-9);
  EXPECT_NEAR(heat[1], 0.9667076712575272, 1e-9);
}

// The bench's mixture: size ratio 2, mass ratio 8, x = 0.5, nu = 21.4 %, e = 0.5. BMCSL
// chi_11 = 1.5754793, chi_12 = 1.6830193, chi_22 = 1.9078021; zeta at T = (1, 2): 0.4124036,
// 0.4320683; free cooling 0.6847092, 1.3152908; heated 1.2599572, 0.7400428.
TEST(MixtureTheory, SizeRatioTwoMassRatioEightByHand) {
  const MixtureState m = binary(2.0, 8.0, 0.5, 0.214);
  const auto chi = bmcsl_contact_values(m);
  EXPECT_NEAR(chi[0], 1.575479266199916, 1e-12);
  EXPECT_NEAR(chi[1], 1.683019293410511, 1e-12);
  EXPECT_NEAR(chi[2], 1.683019293410511, 1e-12);
  EXPECT_NEAR(chi[3], 1.9078020710692634, 1e-12);
  const auto z = cooling_rates(m, {1.0, 2.0});
  EXPECT_NEAR(z[0], 0.41240356548168255, 1e-12);
  EXPECT_NEAR(z[1], 0.432068293674221, 1e-12);
  const auto cool = cooling_temperature_ratios(m);
  EXPECT_NEAR(cool[0], 0.684709165363103, 1e-9);
  EXPECT_NEAR(cool[1], 1.315290834636897, 1e-9);
  const auto heat = heated_temperature_ratios(m);
  EXPECT_NEAR(heat[0], 1.2599572490636612, 1e-9);
  EXPECT_NEAR(heat[1], 0.7400427509363385, 1e-9);
}

// One species, or K identical ones: theory/enskog's cooling rate zeta = (1 - e^2) omega_E / 3
// and its steady F = zeta T / 2; ratios 1.
TEST(MixtureTheory, IdenticalSpeciesAreTheOneSpeciesGas) {
  const MixtureState one{{{1, 1, 1}}, {0.6}, 0.2};
  const double zeta = (1 - 0.36) * collision_frequency(0.2, 2.0) / 3;
  EXPECT_NEAR(cooling_rates(one, {2.0})[0], zeta, 1e-13);
  EXPECT_NEAR(heated_strength(one, 2.0), 0.5 * zeta * 2.0, 1e-13);
  EXPECT_NEAR(heated_temperature(one, heated_strength(one, 2.0)), 2.0, 1e-12);
  const MixtureState three{
      {{1, 1, 0.2}, {1, 1, 0.3}, {1, 1, 0.5}}, std::vector<double>(9, 0.6), 0.2};
  for (double g : cooling_temperature_ratios(three)) EXPECT_NEAR(g, 1.0, 1e-12);
  for (double g : heated_temperature_ratios(three)) EXPECT_NEAR(g, 1.0, 1e-12);
  EXPECT_NEAR(heated_strength(three, 2.0), heated_strength(one, 2.0), 1e-13);
  // nu_ss = omega_E for one species.
  EXPECT_NEAR(collision_frequencies(one, {2.0})[0], collision_frequency(0.2, 2.0), 1e-13);
}

// Elastic collisions: equipartition in the HCS for any masses and sizes (zeta_s = 0 at equal
// temperatures: energy exchange only), and no heated steady state.
TEST(MixtureTheory, ElasticMixtureHasEqualTemperatures) {
  const MixtureState m{
      {{1, 1, 0.3}, {1.7, 10, 0.3}, {0.6, 0.2, 0.4}}, std::vector<double>(9, 1.0), 0.15};
  for (double z : cooling_rates(m, {1.0, 1.0, 1.0})) EXPECT_NEAR(z, 0.0, 1e-15);
  for (double g : cooling_temperature_ratios(m)) EXPECT_NEAR(g, 1.0, 1e-12);
  EXPECT_THROW(heated_temperature_ratios(m), InputError);
}

// Three species: each returned state satisfies its defining equations to round-off.
TEST(MixtureTheory, ThreeSpeciesRatiosSolveTheirBalances) {
  const MixtureState m{{{0.8, 0.5, 0.5}, {1.3, 2.0, 0.3}, {2.0, 10.0, 0.2}},
                       {0.8, 0.6, 0.9, 0.6, 0.4, 1.0, 0.9, 1.0, 0.7},
                       0.2};
  const auto cool = cooling_temperature_ratios(m);
  const auto zc = cooling_rates(m, cool);
  EXPECT_NEAR(0.5 * cool[0] + 0.3 * cool[1] + 0.2 * cool[2], 1.0, 1e-13);
  EXPECT_NEAR(zc[0], zc[1], 1e-11);
  EXPECT_NEAR(zc[0], zc[2], 1e-11);
  const auto heat = heated_temperature_ratios(m);
  const auto zh = cooling_rates(m, heat);
  const double c0 = 0.5 * zh[0] * heat[0], c1 = 2.0 * zh[1] * heat[1], c2 = 10.0 * zh[2] * heat[2];
  EXPECT_NEAR(c0, c1, 1e-11);
  EXPECT_NEAR(c0, c2, 1e-11);
}

TEST(MixtureTheory, BadMixturesAreRefused) {
  MixtureState m = binary(1.5, 2.0, 0.8, 0.2);
  m.species[1].fraction = 0.6;  // fractions sum to 1.1
  EXPECT_THROW(cooling_temperature_ratios(m), InputError);
  m = binary(1.5, 2.0, 0.8, 0.2);
  m.restitution[1] = 0.5;  // not symmetric
  EXPECT_THROW(cooling_temperature_ratios(m), InputError);
  m = binary(1.5, -2.0, 0.8, 0.2);
  EXPECT_THROW(cooling_temperature_ratios(m), InputError);
}

}  // namespace
}  // namespace grangas::theory
