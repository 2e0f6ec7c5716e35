// engine/batch_copy.hpp — (private) the batch re-prediction's copy of the state: positions,
// velocities and cells in the flattened cell order, one array per component.
//
// The vector pair kernels of rebuild() read four consecutive candidates with one load per
// component instead of gathering them from four particle lines (every kernel reads the
// cells). Scratch, not state: refilled at every batch from the synchronised particles, freed
// by Engine::release_scratch() and, without global kicks, after each batch.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "engine/huge_alloc.hpp"

namespace grangas {

class BatchCopy {
 public:
  struct Arrays {
    const double *x, *y, *z, *vx, *vy, *vz;
    const uint32_t* cell;  // packed cell coordinates (Particle::cell)
    const double* rad;     // sigma / 2 of each (species path only; else nullptr)
  };
  // n entries, plus at least 4 zeros after each double array: a four-wide load starting at any
  // entry stays inside (the lanes past the end are masked by the kernels).
  // radii: a seventh array, the radius of each (the species path's contact distances).
  void resize(uint32_t n, bool radii = false) {
    stride_ = (size_t(n) + 4 + 3) & ~size_t(3);
    arrays_ = radii ? 7 : 6;
    if (data_.size() != arrays_ * stride_) data_.assign(arrays_ * stride_, 0.0);
    cell_.resize(n);
  }
  void set_radius(uint32_t k, double r) { data_[6 * stride_ + k] = r; }
  void set(uint32_t k, const Vec3& r, const Vec3& v, uint32_t cell) {
    cell_[k] = cell;
    double* d = data_.data() + k;
    d[0] = r.x, d[stride_] = r.y, d[2 * stride_] = r.z;
    d[3 * stride_] = v.x, d[4 * stride_] = v.y, d[5 * stride_] = v.z;
  }
  Arrays arrays() const {
    const double* d = data_.data();
    return {d,
            d + stride_,
            d + 2 * stride_,
            d + 3 * stride_,
            d + 4 * stride_,
            d + 5 * stride_,
            cell_.data(),
            arrays_ == 7 ? d + 6 * stride_ : nullptr};
  }
  void release() {
    std::vector<double, detail::HugeAlloc<double>>().swap(data_);
    std::vector<uint32_t, detail::HugeAlloc<uint32_t>>().swap(cell_);
    stride_ = 0;
    arrays_ = 6;
  }
  size_t bytes() const { return data_.capacity() * sizeof(double) + cell_.capacity() * 4; }

 private:
  std::vector<double, detail::HugeAlloc<double>> data_;
  std::vector<uint32_t, detail::HugeAlloc<uint32_t>> cell_;
  size_t stride_ = 0, arrays_ = 6;
};

}  // namespace grangas
