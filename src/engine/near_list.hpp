// engine/near_list.hpp — (private) the near-pair lists of a kick interval: for every particle,
// the others within 1 + delta of it when the lists were made (rebuild.cpp, predict.cpp).
//
// With global kicks every particle is re-predicted at the next kick, so the event loop only
// needs partners it can reach before then. If no speed exceeds V_b = delta / (2 (h - t0)),
// a pair farther apart than 1 + delta at t0 cannot touch before the horizon h: its relative
// displacement is at most 2 V_b (h - t0) = delta. So the event loop predicts against these
// lists (~3 partners at nu = 21.4 %) instead of the 27 cells, and needs no cell crossings.
// Compressed rows: the partners of particle i are entries_[offset_[i] .. offset_[i + 1]),
// in the order the batch found the pairs (a function of the state alone).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/huge_alloc.hpp"

namespace grangas {

class NearList {
 public:
  // The batch's pairs, one buffer per z-layer (each written by the one thread offering it).
  void prepare(uint32_t layers) {
    found_.resize(layers);
    for (auto& f : found_) f.clear();
  }
  void add(uint32_t layer, uint32_t i, uint32_t j) {
    found_[layer].push_back(uint64_t(i) << 32 | j);
  }
  // The rows from the layers' pairs, in layer order: counts, running sums, then the pairs
  // in reverse so that each row ends up in the order its pairs were found.
  void build(uint32_t n) {
    offset_.assign(size_t(n) + 1, 0);
    size_t total = 0;
    for (const auto& f : found_) {
      total += 2 * f.size();
      for (uint64_t p : f) ++offset_[p >> 32], ++offset_[uint32_t(p)];
    }
    uint32_t sum = 0;
    for (uint32_t k = 0; k < n; ++k) sum = offset_[k] += sum;
    offset_[n] = sum;
    entries_.resize(total);
    for (size_t l = found_.size(); l-- > 0;)
      for (size_t q = found_[l].size(); q-- > 0;) {
        const uint64_t p = found_[l][q];
        const uint32_t i = uint32_t(p >> 32), j = uint32_t(p);
        entries_[--offset_[j]] = i;
        entries_[--offset_[i]] = j;
      }
  }
  const uint32_t* begin(uint32_t i) const { return entries_.data() + offset_[i]; }
  const uint32_t* end(uint32_t i) const { return entries_.data() + offset_[i + 1]; }
  const std::vector<uint32_t, detail::HugeAlloc<uint32_t>>& offsets() const { return offset_; }
  const std::vector<uint32_t, detail::HugeAlloc<uint32_t>>& entries() const { return entries_; }
  // Engine state restore: the rows as saved (validated by the caller).
  void assign(std::vector<uint32_t> offsets, std::vector<uint32_t> entries) {
    offset_.assign(offsets.begin(), offsets.end());
    entries_.assign(entries.begin(), entries.end());
  }
  void release_found() { std::vector<std::vector<uint64_t>>().swap(found_); }
  void release() {
    release_found();
    std::vector<uint32_t, detail::HugeAlloc<uint32_t>>().swap(offset_);
    std::vector<uint32_t, detail::HugeAlloc<uint32_t>>().swap(entries_);
  }
  size_t bytes() const {
    size_t b = (offset_.capacity() + entries_.capacity()) * 4;
    for (const auto& f : found_) b += f.capacity() * 8;
    return b;
  }

 private:
  std::vector<std::vector<uint64_t>> found_;
  std::vector<uint32_t, detail::HugeAlloc<uint32_t>> offset_, entries_;
};

}  // namespace grangas
