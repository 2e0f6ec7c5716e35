// measure/pair_shells.hpp — exact shell sums of the parallel velocity correlation (Eq. 25) by a
// cell-list pair loop: for each unordered pair in a shell, the product of the peculiar velocities
// projected on the line of centres, split into approaching (r12.v12 < 0, pre-collisional) and
// separating (r12.v12 > 0, post-collisional) pairs (Sec. IV B 2). Used for short range, where the
// splitting and the contact extrapolation live, and as the plain reference pair loop.
#pragma once
#include <vector>

#include "core/vec3.hpp"
#include "measure/shells.hpp"

namespace grangas::measure {

// Unordered-pair sums per shell; "par" is sum of (v_i . r^)(v_j . r^).
struct PairShellSums {
  std::vector<double> pairs, par;            // all pairs
  std::vector<double> pairs_pre, par_pre;    // approaching
  std::vector<double> pairs_post, par_post;  // separating (r12.v12 = 0 counts as neither)
  explicit PairShellSums(int n = 0)
      : pairs(n, 0.0),
        par(n, 0.0),
        pairs_pre(n, 0.0),
        par_pre(n, 0.0),
        pairs_post(n, 0.0),
        par_post(n, 0.0) {}
  void add(const PairShellSums& o);
};

// Sums over the first `n_shells` shells (all must lie below L/2: minimum image). `vel` are the
// peculiar velocities v - ⟨v⟩. Cell list with cells >= r_cut/2 and a +-2 stencil when the box
// holds >= 5 cells a side, else all pairs. Work is split over `threads` std::threads.
PairShellSums exact_pair_sums(const std::vector<Vec3>& pos, const std::vector<Vec3>& vel,
                              double box_length, const Shells& shells, int n_shells, int threads);

}  // namespace grangas::measure
