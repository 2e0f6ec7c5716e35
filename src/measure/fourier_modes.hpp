// measure/fourier_modes.hpp — one Fourier mode of a snapshot's number and momentum density,
// rho(k) = sum_i exp(-i k.r_i) and j(k) = sum_i (v_i - V) exp(-i k.r_i) at k = 2 pi n / L, and
// its energy split along k (longitudinal: sound) and across it (transverse: shear) over the
// equipartition level N T that an equilibrium fluid has at every k. The free-cooling
// observables (cooling_observables.hpp) and Python's grangas.measure.mode_energies use it.
#pragma once
#include <array>
#include <complex>
#include <vector>

#include "core/vec3.hpp"

namespace grangas::measure {

struct FourierMode {
  std::complex<double> density;                  // rho(k)
  std::array<std::complex<double>, 3> momentum;  // j(k), velocities relative to V
};

// k = 2 pi n / box_length; V = mean_velocity (subtracted from every velocity).
FourierMode fourier_mode(const std::vector<Vec3>& pos, const std::vector<Vec3>& vel,
                         const Vec3& mean_velocity, double box_length, const std::array<int, 3>& n);

struct ModeEnergy {
  double longitudinal = 0;  // |j.k^|^2 / (N T)
  double transverse = 0;    // |j - (j.k^) k^|^2 / (2 N T): per transverse component
};

// The mode n of a snapshot, V its mean velocity and T = sum |v - V|^2 / (3N) (Eq. 6).
// Each is 1 on average for uncorrelated velocities; n must not be (0, 0, 0).
ModeEnergy mode_energy(const std::vector<Vec3>& pos, const std::vector<Vec3>& vel,
                       double box_length, const std::array<int, 3>& n);

}  // namespace grangas::measure
