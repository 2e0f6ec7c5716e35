// dsmc/solver.hpp — the DSMC solver of the spatially homogeneous Enskog-Boltzmann equation with
// the white-noise Fokker-Planck term, paper Eq. 5-7: df/dt = chi Q(f, f) + F nabla_v^2 f.
//
// N velocities represent f. One time step dt is split symmetrically (Strang):
//   noise(dt/2), collisions(dt), noise(dt/2),
// where consecutive half noise steps inside advance() are merged into one of dt (the sum of two
// independent Gaussian increments is one with the summed variance), so a call advance(k) costs
// k collision steps and k + 1 noise passes, and leaves the state at a symmetric point.
//
// Collisions: the particles are split into groups of about `group_size` (dsmc/collide.hpp);
// pairs are drawn within a group. The groups are re-dealt every step by a random permutation of
// the particles (serial Fisher-Yates), so any two particles are equally likely partners. Groups run
// in parallel on `threads` threads; every random number is keyed by (seed, stream, step, group or
// particle), and sums are combined in group order, so the result is bit for bit the same for any
// number of threads.
//
// Mixtures (SolverParams::mixture, built by dsmc/mixture.hpp): each particle carries a species
// byte (shuffled with its velocity), collisions use the pair rule of collide.hpp and the noise
// is a momentum increment (noise.hpp); kinetic energy, momentum and T weigh each velocity by
// its mass. One unit species through this path is the one-species solver bit for bit.
#pragma once
#include <cstdint>
#include <vector>

#include "core/snapshot.hpp"
#include "core/vec3.hpp"
#include "dsmc/collide.hpp"

namespace grangas::dsmc {

// The species constants of a mixture; k = 0 (pairs.k) is the one-species gas, m = 1.
struct SolverMixture {
  PairRule pairs;
  std::vector<double> mass, inv_mass;  // per species
  bool empty() const { return pairs.k == 0; }
};

struct SolverParams {
  Kernel kernel = Kernel::HardSpheres;
  double restitution = 1;
  double rate_prefactor = 0;  // n chi pi sigma^2 (Enskog: chi sets the time scale)
  double strength = 0;        // F of Eq. 3; 0 = no forcing (free cooling)
  double dt = 0;              // time step (simulation time units)
  uint32_t group_size = 65536;
  uint64_t seed = 1;
  int threads = 1;
  SolverMixture mixture;  // empty: every particle sigma = m = 1
};

struct SolverStats {
  uint64_t steps = 0, candidates = 0, collisions = 0, majorant_raises = 0;
  double dissipated_energy = 0, injected_energy = 0;
  double ke_integral = 0;  // time integral of the kinetic energy (step ends x dt)
};

class Solver {
 public:
  // `velocities` should have zero total momentum sum m v (the solver keeps it); `species` gives
  // each velocity's species (required with a mixture, empty otherwise).
  Solver(const SolverParams& p, std::vector<Vec3> velocities, std::vector<uint8_t> species = {});

  void advance(uint64_t steps);
  double time() const { return time_; }
  uint32_t size() const { return n_; }
  const std::vector<Vec3>& velocities() const { return v_; }
  // Species of velocities()[i] (empty without a mixture; permuted with the velocities).
  const std::vector<uint8_t>& species() const { return sp_; }
  double kinetic_energy() const { return ke_; }
  // Eq. 6 with the centre-of-mass velocity removed: sum m |v - V|^2 / (3N).
  double temperature() const;
  Vec3 momentum() const;  // sum m v
  const SolverStats& stats() const { return stats_; }
  const SolverParams& params() const { return p_; }
  uint32_t groups() const { return groups_; }
  void set_strength(double f) { p_.strength = f; }
  // Multiplies every velocity relative to the centre of mass by `factor` (P set to 0) (the scaled
  // variables of free cooling: the kinetic equation without noise is invariant under v -> a v, t ->
  // t / a, so rescaling to a fixed T keeps f(c) exact while the time step stays a fixed fraction of
  // the collision time).
  void rescale(double factor);
  // The velocities as a measurement snapshot (no positions; ids 0..N-1).
  Snapshot snapshot(double box_length) const;

 private:
  void collide();
  void noise(double h);
  double mass_of(uint32_t i) const { return sp_.empty() ? 1.0 : p_.mixture.mass[sp_[i]]; }
  uint32_t group_begin(uint32_t b) const;
  template <class Fn>
  void for_groups(Fn&& fn) const;

  SolverParams p_;
  uint32_t n_ = 0, groups_ = 1;
  std::vector<Vec3> v_;
  std::vector<uint8_t> sp_;
  double total_mass_ = 0;
  double time_ = 0, ke_ = 0;
  uint64_t noise_step_ = 0;
  SolverStats stats_;
};

}  // namespace grangas::dsmc
