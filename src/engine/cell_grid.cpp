#include "engine/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grangas {

void CellGrid::init(double box_length, double min_width, uint32_t n_particles) {
  l_ = box_length;
  m_ = uint32_t(std::floor(box_length / min_width));
  m_ = std::min<uint32_t>(m_, 1023);
  if (m_ < 3) throw std::invalid_argument("CellGrid: the box must be at least 3 diameters wide");
  w_ = l_ / m_;
  inv_w_ = 1.0 / w_;
  head_.assign(size_t(m_) * m_ * m_, kNone);
  prev_.assign(n_particles, kNone);
}

uint32_t CellGrid::cell_of(double x, double y, double z) const {
  auto c = [&](double u) {
    return std::min<uint32_t>(uint32_t(std::max(0.0, u * inv_w_)), m_ - 1);
  };
  return pack(c(x), c(y), c(z));
}

void CellGrid::clear() {
  std::fill(head_.begin(), head_.end(), kNone);
}

bool CellGrid::restore(const std::vector<uint32_t>& heads, const Particle* part, uint32_t n) {
  if (heads.size() != head_.size() || prev_.size() != n) return false;
  std::vector<uint8_t> seen(n, 0);
  uint32_t count = 0;
  for (uint32_t c = 0; c < heads.size(); ++c) {
    uint32_t before = kNone;
    for (uint32_t i = heads[c]; i != kNone; i = part[i].next) {
      // A link out of range, a second visit (a cycle or a shared tail) or a particle on the
      // list of another cell: not a state this engine wrote.
      if (i >= n || seen[i]) return false;
      const uint32_t cell = part[i].cell;
      if (cell >> 30 || coord(cell, 0) >= m_ || coord(cell, 1) >= m_ || coord(cell, 2) >= m_ ||
          linear(cell) != c)
        return false;
      seen[i] = 1;
      prev_[i] = before;
      before = i;
      ++count;
    }
  }
  if (count != n) return false;
  head_.assign(heads.begin(), heads.end());
  return true;
}

}  // namespace grangas
