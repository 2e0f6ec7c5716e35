// theory/mixture.hpp — Enskog theory of a homogeneous mixture of smooth inelastic hard
// spheres in the Maxwellian approximation: BMCSL contact values chi_st, the partial cooling
// rates zeta_s of Garzo & Dufty, PRE 60, 5706 (1999), and the temperature ratios they imply
// in free cooling (all zeta_s equal) and under white-noise heating with equal random forces on
// every grain (each species' balance, Barrat & Trizac, Granular Matter 4, 57 (2002)).
//
// Units k_B = 1; sigma_s and m_s as given; T_s = m_s <v^2>_s / 3, the mixture's T = sum x_s T_s
// (x_s = n_s / n). docs/mixtures.md derives every formula.
#pragma once
#include <vector>

namespace grangas::theory {

struct MixtureSpecies {
  double diameter = 1, mass = 1;
  double fraction = 1;  // x_s = n_s / n (the fractions sum to 1)
};

struct MixtureState {
  std::vector<MixtureSpecies> species;
  std::vector<double> restitution;  // e_st, K x K row-major, symmetric
  double volume_fraction = 0;       // nu = sum_s n_s pi sigma_s^3 / 6
};

// Throws grangas::InputError unless the state is a mixture theory can describe: K >= 1,
// diameters and masses finite and > 0, fractions >= 0 summing to 1 (within 1e-9), e_st in
// [0, 1] and symmetric, 0 < nu < 0.74 (the close packing of equal spheres; a mixture's own
// limit is higher, but the Enskog contact values are only tested below it).
void check_mixture(const MixtureState& m);

// Number densities n_s = x_s n, n = nu / (pi <sigma^3> / 6).
std::vector<double> number_densities(const MixtureState& m);

// Boublik-Mansoori-Carnahan-Starling-Leland contact values (Boublik, J. Chem. Phys. 53, 471
// (1970); Mansoori et al., J. Chem. Phys. 54, 1523 (1971)), xi_k = (pi/6) sum_s n_s sigma_s^k:
// chi_st = 1/(1 - xi3) + 3 D xi2 / (1 - xi3)^2 + 2 D^2 xi2^2 / (1 - xi3)^3, D = s_s s_t / (s_s +
// s_t). One species: the Carnahan-Starling chi(nu). K x K row-major.
std::vector<double> bmcsl_contact_values(const MixtureState& m);

// Partial cooling rates at species temperatures T_s (Maxwellian approximation):
// zeta_s = (8 sqrt(pi) / 3) sum_t n_t chi_st sigma_st^2 mu_ts (1 + e_st) sqrt(2 T_s/m_s + 2
// T_t/m_t)
//          [1 - (mu_ts / 2)(1 + e_st)(1 + m_s T_t / (m_t T_s))],   mu_ts = m_t / (m_s + m_t),
// so that collisions drain species s's energy as dT_s/dt = -zeta_s T_s. One species:
// zeta = (4/3) sqrt(pi) n chi sigma^2 (1 - e^2) sqrt(T), theory/enskog's cooling rate.
std::vector<double> cooling_rates(const MixtureState& m, const std::vector<double>& temperatures);

// Collision frequencies nu_st = n_t chi_st pi sigma_st^2 sqrt(8 (T_s/m_s + T_t/m_t) / pi):
// collisions per unit time of one grain of s with grains of t (Maxwellians at T_s, T_t).
std::vector<double> collision_frequencies(const MixtureState& m,
                                          const std::vector<double>& temperatures);

// gamma_s = T_s / T of the homogeneous cooling state: zeta_s equal for all s, sum x_s gamma_s = 1.
// Does not depend on T (every zeta_s scales as sqrt(T)). All e_st = 1: gamma_s = 1.
std::vector<double> cooling_temperature_ratios(const MixtureState& m);

// gamma_s = T_s / T of the steady state heated by kicks of equal momentum +-xi on every grain
// (white noise of strength F, Eq. 3, so species s gains 3F/m_s per grain and unit time): the
// balance (3/2) zeta_s T_s = 3 F / m_s, i.e. m_s zeta_s gamma_s equal for all s. Does not depend
// on F. Throws InputError if every e_st = 1 (no steady state: the gas heats without bound).
std::vector<double> heated_temperature_ratios(const MixtureState& m);

// The mixture temperature T of that steady state at noise strength F (and back): with the
// ratios gamma_s, m_1 zeta_1(gamma T) gamma_1 T = 2 F, and zeta scales as sqrt(T).
double heated_temperature(const MixtureState& m, double strength);
double heated_strength(const MixtureState& m, double temperature);

}  // namespace grangas::theory
