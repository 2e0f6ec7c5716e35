// engine/near_list.hpp — (private) the near-pair lists of a kick interval: for every particle,
// the others within 1 + delta of it when the lists were made (rebuild.cpp, near_lists.cpp).
//
// With global kicks every particle is re-predicted at the next kick, so the event loop only
// needs partners it can reach before then. If no speed exceeds V_b = delta / (2 (h - t0)),
// a pair farther apart than 1 + delta at t0 cannot touch before the horizon h: its relative
// displacement is at most 2 V_b (h - t0) = delta. So the event loop predicts against these
// lists (~3 partners at nu = 21.4 %) instead of the 27 cells, and needs no cell crossings.
// Compressed rows: the partners of particle i are entries_[offset_[i] .. offset_[i + 1]),
// in increasing index.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <utility>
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
  // The rows from the layers' pairs, in steps that threads can share (Engine::build_lists):
  // count each layer's pairs into the rows of both ends (layers z and z + 1 may not be counted
  // or filled at once: they share rows), turn counts into offsets, fill each layer's pairs, then
  // sort each row by partner index, so the rows do not depend on the order of the steps.
  void reset(uint32_t n) {
    offset_.assign(size_t(n) + 1, 0);
    cursor_.resize(n);
  }
  void count_layer(uint32_t l) {
    for (uint64_t p : found_[l]) ++offset_[p >> 32], ++offset_[uint32_t(p)];
  }
  void offsets_from_counts(uint32_t n) {
    uint64_t sum = 0;
    for (uint32_t k = 0; k < n; ++k) {
      const uint32_t c = offset_[k];
      if (sum > UINT32_MAX) break;
      offset_[k] = cursor_[k] = uint32_t(sum);
      sum += c;
    }
    if (sum > UINT32_MAX)  // rows of 32-bit offsets: a skin far beyond any use
      throw std::length_error("near-pair lists above 2^32 entries: lower engine list_skin");
    offset_[n] = uint32_t(sum);
    entries_.resize(sum);
  }
  void fill_layer(uint32_t l) {
    for (uint64_t p : found_[l]) {
      const uint32_t i = uint32_t(p >> 32), j = uint32_t(p);
      entries_[cursor_[i]++] = j;
      entries_[cursor_[j]++] = i;
    }
  }
  void sort_rows(uint32_t k0, uint32_t k1) {
    for (uint32_t k = k0; k < k1; ++k)  // insertion sort: a row holds a few partners
      for (uint32_t q = offset_[k] + 1; q < offset_[k + 1]; ++q)
        for (uint32_t r = q; r > offset_[k] && entries_[r - 1] > entries_[r]; --r)
          std::swap(entries_[r - 1], entries_[r]);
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
  void release_found() {
    std::vector<std::vector<uint64_t>>().swap(found_);
    std::vector<uint32_t, detail::HugeAlloc<uint32_t>>().swap(cursor_);
  }
  void release() {
    release_found();
    std::vector<uint32_t, detail::HugeAlloc<uint32_t>>().swap(offset_);
    std::vector<uint32_t, detail::HugeAlloc<uint32_t>>().swap(entries_);
  }
  size_t bytes() const {
    size_t b = (offset_.capacity() + entries_.capacity() + cursor_.capacity()) * 4;
    for (const auto& f : found_) b += f.capacity() * 8;
    return b;
  }

 private:
  std::vector<std::vector<uint64_t>> found_;
  std::vector<uint32_t, detail::HugeAlloc<uint32_t>> offset_, entries_;
  std::vector<uint32_t, detail::HugeAlloc<uint32_t>> cursor_;  // build: next free slot per row
};

}  // namespace grangas
