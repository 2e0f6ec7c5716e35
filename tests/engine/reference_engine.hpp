// tests/engine/reference_engine.hpp — the naive reference platform (as OpenMM's): O(N^2)
// per event, every particle always at the current time, no cells, no calendar, no
// horizon. Written for clarity only, to check the fast engine event by event.
#pragma once
#include <optional>
#include <vector>

#include "core/vec3.hpp"
#include "engine/engine.hpp"  // CollisionRecord
#include "forcing/white_noise.hpp"

namespace grangas::testing {

class ReferenceEngine {
 public:
  ReferenceEngine(double box, double restitution, double guard_speed, std::vector<Vec3> pos,
                  std::vector<Vec3> vel, std::optional<WhiteNoiseParams> forcing,
                  double tc_time = 0);
  // A mixture (engine/species.hpp): species[id] of each sphere; contact at (sigma_i +
  // sigma_j) / 2, the reduced-mass collision rule, kicks of +-xi in momentum. Call first.
  void set_species(const Mixture& mx, std::vector<uint8_t> species);
  void advance_to(double t);
  const std::vector<Vec3>& positions() const { return r_; }  // by id, wrapped into [0, L)
  const std::vector<Vec3>& velocities() const { return v_; }
  const std::vector<CollisionRecord>& log() const { return log_; }

 private:
  Vec3 separation(int i, int j) const;  // minimum image of r_j - r_i
  double collision_time(int i, int j) const;
  void drift(double dt);
  void collide(int i, int j);
  void kick();

  double sigma(int i, int j) const;
  double l_, e_, guard_, tc_, t_ = 0;
  Mixture mx_;
  std::vector<uint8_t> species_;
  std::vector<Vec3> r_, v_;
  std::vector<double> last_;  // TC model: time of each sphere's last collision
  std::optional<WhiteNoise> noise_;
  uint64_t step_ = 0;
  std::vector<CollisionRecord> log_;
};

}  // namespace grangas::testing
