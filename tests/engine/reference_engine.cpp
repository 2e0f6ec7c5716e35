#include "engine/reference_engine.hpp"

#include <cmath>
#include <limits>

namespace grangas::testing {

ReferenceEngine::ReferenceEngine(double box, double restitution, double guard_speed,
                                 std::vector<Vec3> pos, std::vector<Vec3> vel,
                                 std::optional<WhiteNoiseParams> forcing, double tc_time)
    : l_(box),
      e_(restitution),
      guard_(guard_speed),
      tc_(tc_time),
      r_(std::move(pos)),
      v_(std::move(vel)) {
  if (forcing) noise_.emplace(*forcing, uint32_t(r_.size()));
}

void ReferenceEngine::set_species(const Mixture& mx, std::vector<uint8_t> species) {
  mx_ = mx;
  species_ = std::move(species);
}

double ReferenceEngine::sigma(int i, int j) const {
  if (mx_.empty()) return 1.0;
  return 0.5 * (mx_.species[species_[i]].diameter + mx_.species[species_[j]].diameter);
}

Vec3 ReferenceEngine::separation(int i, int j) const {
  Vec3 d = r_[j] - r_[i];
  for (int k = 0; k < 3; ++k) d[k] -= l_ * std::round(d[k] / l_);
  return d;
}

// Smallest positive root of |d + u t| = sigma_ij (textbook form). A pair overlapping by round-off
// (c <= 0) collides now only if its path would deepen the overlap by more than it already
// is, b^2 / uu > -c; otherwise it grazes apart (the fast engine's rule, engine/pair_time.hpp).
double ReferenceEngine::collision_time(int i, int j) const {
  const Vec3 d = separation(i, j), u = v_[j] - v_[i];
  const double s = sigma(i, j);
  const double b = dot(d, u), uu = dot(u, u), c = dot(d, d) - s * s;
  if (b >= 0) return std::numeric_limits<double>::infinity();
  if (c <= 0) return b * b > -c * uu ? 0.0 : std::numeric_limits<double>::infinity();
  const double disc = b * b - uu * c;
  if (disc < 0) return std::numeric_limits<double>::infinity();
  return std::max(0.0, (-b - std::sqrt(disc)) / uu);
}

void ReferenceEngine::drift(double dt) {
  for (size_t i = 0; i < r_.size(); ++i) {
    r_[i] += dt * v_[i];
    for (int k = 0; k < 3; ++k) r_[i][k] -= l_ * std::floor(r_[i][k] / l_);
  }
  t_ += dt;
}

void ReferenceEngine::collide(int i, int j) {
  const Vec3 d = separation(i, j);
  const Vec3 n = (1.0 / norm(d)) * d;
  const double g = dot(v_[i] - v_[j], n);
  const size_t k = mx_.species.size();
  const double e_pair =
      mx_.restitution.empty() ? e_ : mx_.restitution[species_[i] * k + species_[j]];
  double e = g < guard_ ? 1.0 : e_pair;
  // TC model: elastic if either sphere collided less than tc ago (memory kept across calls).
  if (g >= guard_ && tc_ > 0 && (t_ - last_[i] < tc_ || t_ - last_[j] < tc_)) e = 1.0;
  if (tc_ > 0) last_[i] = last_[j] = t_;
  // Masses m_i, m_j: the normal impulse (1 + e) g m_i m_j / (m_i + m_j) on each.
  const double mi = mx_.empty() ? 1.0 : mx_.species[species_[i]].mass;
  const double mj = mx_.empty() ? 1.0 : mx_.species[species_[j]].mass;
  if (g > 0) {
    const double impulse = (1 + e) * g * mi * mj / (mi + mj);
    v_[i] -= (impulse / mi) * n;
    v_[j] += (impulse / mj) * n;
  }
  log_.push_back({t_, uint32_t(i), uint32_t(j)});
}

void ReferenceEngine::kick() {
  const uint32_t n = uint32_t(r_.size());
  std::vector<uint32_t> ids;
  if (noise_->global()) {
    std::vector<uint32_t> slot;
    noise_->select_all(step_, slot);
    ids.assign(noise_->kicked(), 0);
    for (uint32_t id = 0; id < n; ++id)
      if (slot[id] != WhiteNoise::kNotKicked) ids[slot[id]] = id;
  } else {
    noise_->select_few(step_, ids);
  }
  for (uint32_t k = 0; k < ids.size(); ++k) {
    const double m = mx_.empty() ? 1.0 : mx_.species[species_[ids[k]]].mass;
    v_[ids[k]] += (1.0 / m) * noise_->kick_for_slot(step_, k);  // equal momenta +-xi
  }
  ++step_;
}

void ReferenceEngine::advance_to(double t_end) {
  // A pair that just collided is separating and is not considered again until one of the
  // two changes course (the same rule as the fast engine).
  int last_i = -1, last_j = -1;
  const int n = int(r_.size());
  if (last_.size() != r_.size()) last_.assign(r_.size(), -std::numeric_limits<double>::infinity());
  for (;;) {
    double best = std::numeric_limits<double>::infinity();
    int bi = -1, bj = -1;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        if (i == last_i && j == last_j) continue;
        const double tc = collision_time(i, j);
        if (tc < best) best = tc, bi = i, bj = j;
      }
    const double t_kick =
        noise_ ? double(step_ + 1) * noise_->interval() : std::numeric_limits<double>::infinity();
    const double t_next = std::min(t_ + best, t_kick);
    if (!(t_next < t_end)) break;
    if (t_kick <= t_ + best) {
      drift(t_kick - t_);
      kick();
      last_i = last_j = -1;
    } else {
      drift(best);
      collide(bi, bj);
      last_i = bi, last_j = bj;
    }
  }
  drift(t_end - t_);
}

}  // namespace grangas::testing
