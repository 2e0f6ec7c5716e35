// measure/cooling_observables.hpp — what the free-cooling protocol records of one snapshot
// (docs/cooling.md): the granular temperature, the Sonine coefficients a2 and a3 from the
// velocity moments, the momentum-density mode temperatures at the smallest wave number of the
// box (shear = transverse, longitudinal), the density mode S(k_min), and the largest coarse-cell
// density contrast (the densest cluster, resolved at the coarse-cell size).
#pragma once
#include "core/snapshot.hpp"

namespace grangas::measure {

struct CoolingObservables {
  double temperature = 0;  // sum |v - V|^2 / (3N), V the mean velocity (Eq. 6)
  double a2 = 0;           // <c^4> = (15/4)(1 + a2), c = (v - V) / sqrt(2T) (Eq. 20)
  double a3 = 0;           // <c^6> = (105/8)(1 + 3 a2 - a3) (Eq. 21, k = 3)
  // Mode temperatures at |k| = 2 pi / L along x, y, z, j(k) = sum_i v_i exp(-i k.r_i):
  // shear = <|j_perp|^2> / N over the 6 transverse components, longitudinal = <|j_par|^2> / N
  // over the 3 longitudinal ones. Both equal T for uncorrelated velocities; the shear
  // instability of the HCS makes shear grow relative to T.
  double shear_temperature = 0, longitudinal_temperature = 0;
  double density_mode = 0;      // S(k_min) = <|rho(k)|^2> / N over the 3 axes (1 for an ideal gas)
  double density_contrast = 0;  // max over coarse cells of n_cell / ⟨n_cell⟩
  int coarse_cells = 0;         // cells per side of the coarse grid (mean occupancy >= 20)
};

CoolingObservables cooling_observables(const Snapshot& snap);

}  // namespace grangas::measure
