// engine/cell_grid.hpp — cubic cell grid with intrusive doubly linked lists.
//
// Cells are at least one diameter wide, so all possible collision partners of a particle
// lie in its own and the 26 surrounding cells. Coordinates are packed in one uint32
// (10 bits each, M <= 1023 cells per side) so that no division is needed in the hot loop.
// The forward link of each list lives in the Particle itself (Particle::next, same cache
// line as the data the neighbour loops read); the grid keeps the heads and back links.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/huge_alloc.hpp"
#include "engine/particle.hpp"

namespace grangas {

class CellGrid {
 public:
  static constexpr uint32_t kNone = 0xFFFFFFFFu;

  // M cells per side for a box of side L, cells no narrower than min_width (>= sigma).
  void init(double box_length, double min_width, uint32_t n_particles);
  uint32_t per_side() const { return m_; }
  double width() const { return w_; }
  double box() const { return l_; }

  static uint32_t pack(uint32_t cx, uint32_t cy, uint32_t cz) { return cx | cy << 10 | cz << 20; }
  static uint32_t coord(uint32_t packed, int axis) { return (packed >> (10 * axis)) & 1023u; }
  uint32_t linear(uint32_t packed) const {
    return coord(packed, 0) + m_ * (coord(packed, 1) + m_ * coord(packed, 2));
  }
  // True when no neighbour of the cell wraps around the box: its 26 neighbours are at
  // fixed linear offsets and need no periodic shift.
  bool interior(uint32_t packed) const {
    return coord(packed, 0) - 1u < m_ - 2u && coord(packed, 1) - 1u < m_ - 2u &&
           coord(packed, 2) - 1u < m_ - 2u;
  }
  // Linear offset of the neighbour (dx, dy, dz) of an interior cell.
  int32_t offset(int dx, int dy, int dz) const {
    return dx + int32_t(m_) * (dy + int32_t(m_) * dz);
  }
  uint32_t cell_of(double x, double y, double z) const;  // packed, positions in [0, L)

  uint32_t head(uint32_t linear_cell) const { return head_[linear_cell]; }
  const uint32_t* heads() const { return head_.data(); }
  void clear();
  void insert(Particle* part, uint32_t i, uint32_t linear_cell) {
    const uint32_t h = head_[linear_cell];
    part[i].next = h;
    prev_[i] = kNone;
    if (h != kNone) prev_[h] = i;
    head_[linear_cell] = i;
  }
  void remove(Particle* part, uint32_t i, uint32_t linear_cell) {
    const uint32_t p = prev_[i], n = part[i].next;
    if (p != kNone)
      part[p].next = n;
    else
      head_[linear_cell] = n;
    if (n != kNone) prev_[n] = p;
  }
  size_t bytes() const { return 4 * (head_.capacity() + prev_.capacity()); }
  // Engine state restore: puts back the heads and rebuilds the back links from the forward
  // links; false unless every particle is on exactly one list, the one of its own cell.
  bool restore(const std::vector<uint32_t>& heads, const Particle* part, uint32_t n);

 private:
  uint32_t m_ = 0;
  double w_ = 0, l_ = 0, inv_w_ = 0;
  std::vector<uint32_t, detail::HugeAlloc<uint32_t>> head_, prev_;
};

}  // namespace grangas
