// dsmc/solver.cpp — time stepping of the DSMC solver: Strang splitting of collisions and noise,
// groups in parallel, deterministic reductions.
#include "dsmc/solver.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>
#include <utility>

#include "core/random.hpp"
#include "dsmc/noise.hpp"

namespace grangas::dsmc {

namespace {
// Particle slot of the random stream that draws the shuffle of a step.
constexpr uint32_t kShuffleSlot = 0xFFFFFFFFu;
}  // namespace

Solver::Solver(const SolverParams& p, std::vector<Vec3> velocities, std::vector<uint8_t> species)
    : p_(p), n_(uint32_t(velocities.size())), v_(std::move(velocities)), sp_(std::move(species)) {
  if (n_ < 2) throw std::invalid_argument("DSMC needs at least 2 particles");
  if (!(p_.dt > 0)) throw std::invalid_argument("DSMC time step must be > 0");
  if (p_.group_size < 2) throw std::invalid_argument("DSMC group size must be >= 2");
  const SolverMixture& mx = p_.mixture;
  if (mx.empty() != sp_.empty() || (!sp_.empty() && sp_.size() != n_))
    throw std::invalid_argument("DSMC: a mixture needs one species per velocity, none without");
  if (!mx.empty()) {
    const size_t k = mx.pairs.k;
    if (mx.mass.size() != k || mx.inv_mass.size() != k || mx.pairs.weight.size() != k * k ||
        mx.pairs.kick.size() != k * k || mx.pairs.loss.size() != k * k || k > 256)
      throw std::invalid_argument("DSMC: the mixture's tables must be K and K x K");
    for (uint8_t s : sp_)
      if (s >= k) throw std::invalid_argument("DSMC: a particle's species is not in the mixture");
  }
  groups_ = (n_ + p_.group_size - 1) / p_.group_size;
  for (uint32_t i = 0; i < n_; ++i) {
    ke_ += 0.5 * (mass_of(i) * norm2(v_[i]));
    total_mass_ += mass_of(i);
  }
}

uint32_t Solver::group_begin(uint32_t b) const {
  const uint32_t base = n_ / groups_, extra = n_ % groups_;
  return b * base + std::min(b, extra);
}

// Runs fn(b) for every group b on up to p_.threads threads (dynamic assignment; each fn(b)
// touches only its own group and result slot, so the order does not matter).
template <class Fn>
void Solver::for_groups(Fn&& fn) const {
  const int workers = std::min<int>(p_.threads, int(groups_));
  if (workers <= 1) {
    for (uint32_t b = 0; b < groups_; ++b) fn(b);
    return;
  }
  std::atomic<uint32_t> next{0};
  auto work = [&] {
    for (uint32_t b; (b = next.fetch_add(1)) < groups_;) fn(b);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

void Solver::collide() {
  const uint64_t step = stats_.steps;
  // The groups are re-dealt every step by a random permutation (Fisher-Yates, serial, so the
  // same for any thread count). A cyclic offset of fixed index ranges, as before, kept the
  // particles on a ring where partners are index neighbours: momentum and energy then spread
  // by diffusion along the ring, a slow 1-D "hydrodynamics" of index space. With more than ~3
  // groups its shear-like modes outlived the cooling (scaled a2 0.008 instead of 0.047 at
  // N = 4096 in 4 groups) and ran away in long scaled runs. Particle identity means nothing
  // in the DSMC (no positions, no velocity correlations), so shuffling the velocities is free.
  if (groups_ > 1) {
    RandomStream rs(p_.seed, Stream::Dsmc, step, kShuffleSlot);
    // The swap partners depend on the stream alone: drawn a batch ahead and prefetched, so the
    // random accesses (the velocities are ~24 N bytes, beyond the caches at the paper's N)
    // overlap instead of queueing. The same draws in the same order: the same permutation.
    constexpr uint32_t kAhead = 32;
    uint32_t partner[kAhead];
    for (uint32_t i = n_ - 1; i > 0;) {
      const uint32_t batch = std::min(kAhead, i);
      for (uint32_t b = 0; b < batch; ++b) {
        partner[b] = rs.below(i - b + 1);
        __builtin_prefetch(&v_[partner[b]], 1);
      }
      if (sp_.empty()) {
        for (uint32_t b = 0; b < batch; ++b, --i) std::swap(v_[i], v_[partner[b]]);
      } else {
        for (uint32_t b = 0; b < batch; ++b, --i) {
          std::swap(v_[i], v_[partner[b]]);
          std::swap(sp_[i], sp_[partner[b]]);
        }
      }
    }
  }
  CollisionStep cs;
  cs.kernel = p_.kernel;
  cs.restitution = p_.restitution;
  cs.rate_prefactor = p_.rate_prefactor;
  cs.dt = p_.dt;
  cs.mixture = sp_.empty() ? nullptr : &p_.mixture.pairs;
  // Maxwellian mean relative speed at the current T: 4 sqrt(T / pi) (theory/enskog.hpp).
  cs.mean_speed = 4.0 * std::sqrt(std::max(0.0, 2.0 * ke_ / (3.0 * n_)) / std::numbers::pi);
  std::vector<CollisionCounts> out(groups_);
  for_groups([&](uint32_t b) {
    const Group g{v_.data(), n_, group_begin(b), group_begin(b + 1) - group_begin(b),
                  sp_.empty() ? nullptr : sp_.data()};
    RandomStream rng(p_.seed, Stream::Dsmc, step, b);
    out[b] = collide_group(cs, g, rng);
  });
  for (const CollisionCounts& c : out) {
    stats_.candidates += c.candidates;
    stats_.collisions += c.collisions;
    stats_.majorant_raises += c.majorant_raises;
    stats_.dissipated_energy += c.dissipated;
    ke_ -= c.dissipated;
  }
}

void Solver::noise(double h) {
  if (!(p_.strength > 0)) return;
  const double sigma = std::sqrt(2.0 * p_.strength * h * n_ / (n_ - 1.0));
  NoiseMasses mx;
  if (!sp_.empty()) mx = {sp_.data(), p_.mixture.mass.data(), p_.mixture.inv_mass.data()};
  std::vector<NoiseSums> sums(groups_);
  for_groups([&](uint32_t b) {
    sums[b] =
        add_increments(v_, group_begin(b), group_begin(b + 1), p_.seed, noise_step_, sigma, mx);
  });
  Vec3 xi{0, 0, 0};
  double ke_before = 0;
  for (const NoiseSums& s : sums) {
    xi += s.xi_sum;
    ke_before += s.ke_before;
  }
  const Vec3 mean = (1.0 / n_) * xi;
  std::vector<double> ke(groups_);
  for_groups(
      [&](uint32_t b) { ke[b] = subtract_mean(v_, group_begin(b), group_begin(b + 1), mean, mx); });
  double ke_after = 0;
  for (double k : ke) ke_after += k;
  stats_.injected_energy += ke_after - ke_before;
  ke_ = ke_after;
  ++noise_step_;
}

void Solver::advance(uint64_t steps) {
  if (steps == 0) return;
  noise(0.5 * p_.dt);
  for (uint64_t s = 0; s < steps; ++s) {
    collide();
    ++stats_.steps;
    time_ += p_.dt;
    const double ke_collided = ke_;
    const bool merged = s + 1 < steps;
    noise(merged ? p_.dt : 0.5 * p_.dt);
    // KE at the symmetric point (after half of the merged noise step), so that the time
    // average is not biased by the half step of noise input that belongs to the next step.
    const double ke_sym = merged ? ke_collided + 0.5 * (ke_ - ke_collided) : ke_;
    stats_.ke_integral += ke_sym * p_.dt;
  }
}

Vec3 Solver::momentum() const {
  Vec3 m{0, 0, 0};
  if (sp_.empty()) {
    for (const Vec3& u : v_) m += u;
  } else {
    for (uint32_t i = 0; i < n_; ++i) m += mass_of(i) * v_[i];
  }
  return m;
}

double Solver::temperature() const {
  const Vec3 mean = (1.0 / total_mass_) * momentum();  // total_mass_ = N exactly for m = 1
  double s = 0;
  for (uint32_t i = 0; i < n_; ++i) s += mass_of(i) * norm2(v_[i] - mean);
  return s / (3.0 * n_);
}

Snapshot Solver::snapshot(double box_length) const {
  Snapshot s;
  s.time = time_;
  s.box_length = box_length;
  s.vel = v_;
  s.id.resize(n_);
  for (uint32_t i = 0; i < n_; ++i) s.id[i] = i;
  return s;
}

void Solver::rescale(double factor) {
  // The kinetic energy is summed again rather than scaled: free cooling rescales after every
  // step by ~(1 + zeta dt), which would amplify any rounding in the running ke_ (updated by
  // the collisions' dissipation only, there is no noise step to resum it) by exp(zeta t) —
  // a long scaled run drifted to a negative ke_.
  // Rescaled about the centre of mass, which is set to rest: multiplying the rounding-level
  // total momentum by ~(1 + zeta dt / 2) every step grew it as exp(zeta t / 2) (to |P| = 21 at
  // N = 200,000 after 220 tau), and with it g_max = 2 max|v| and the candidate count — the
  // 420-tau DSMC of CoolingLong did not finish in 30 min.
  const Vec3 mean = (1.0 / total_mass_) * momentum();
  double s = 0;
  for (uint32_t i = 0; i < n_; ++i) {
    v_[i] = factor * (v_[i] - mean);
    s += mass_of(i) * norm2(v_[i]);
  }
  ke_ = 0.5 * s;
}

}  // namespace grangas::dsmc
