// engine/event_tree.hpp — the event calendar: a 4-ary tournament tree.
//
// One leaf per particle (its single pending event) plus one leaf for the system
// (kicks, stop). Each inner node keeps the earliest (time, leaf) of its four children, so
// the next event is the root, an update walks one leaf-to-root path (log4 N levels, one
// cache line each: the four children of a node are one aligned 64-byte group) and stops
// early once an ancestor is unchanged, and a rebuild after a global kick is O(N).
// Ties go to the lowest leaf, so the root is always the least (time, leaf) pair: the
// calendar order is a function of the event times alone.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

#include "engine/huge_alloc.hpp"

namespace grangas {

class EventTree {
 public:
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  void resize(uint32_t leaves) {
    // Level 0: leaf times only (the leaf is its index). Level k > 0: ceil(size(k-1) / 4)
    // nodes, each array padded to a multiple of 4 so that every group of 4 is complete.
    count_.clear();
    uint32_t c = leaves;
    count_.push_back(c);
    while (c > 1) {
      c = (c + 3) / 4;
      count_.push_back(c);
    }
    leaf_time_.assign(pad4(leaves), kNever);
    levels_ = uint32_t(count_.size());
    offset_.assign(levels_, 0);
    size_t total = 0;
    for (uint32_t k = 1; k < levels_; ++k) {
      offset_[k] = total;
      total += pad4(count_[k]);
    }
    nodes_.assign(total, Node{kNever, 0, 0});
    single_ = Node{kNever, 0, 0};
    build();
  }
  uint32_t top() const { return root().leaf; }
  double top_time() const { return root().time; }
  double time_of(uint32_t leaf) const { return leaf_time_[leaf]; }

  void update(uint32_t leaf, double t) {
    leaf_time_[leaf] = t;
    if (levels_ == 1) {
      single_ = Node{t, leaf, 0};
      return;
    }
    uint32_t k = leaf >> 2;
    {  // level 1 from the leaf times
      const Node best = least_leaf_of_group(k);
      Node& nd = nodes_[offset_[1] + k];
      if (nd.leaf == best.leaf && nd.time == best.time) return;
      nd.time = best.time;
      nd.leaf = best.leaf;
    }
    for (uint32_t lev = 2; lev < levels_; ++lev) {
      const Node* c = &nodes_[offset_[lev - 1] + (size_t(k >> 2) << 2)];
      k >>= 2;
      const Node* w = c;
      if (c[1].time < w->time) w = c + 1;
      if (c[2].time < w->time) w = c + 2;
      if (c[3].time < w->time) w = c + 3;
      Node& nd = nodes_[offset_[lev] + k];
      if (nd.leaf == w->leaf && nd.time == w->time) return;  // the rest of the path is unchanged
      nd.time = w->time;
      nd.leaf = w->leaf;
    }
  }
  // Set leaf times without propagating; call build() afterwards.
  void set_leaf(uint32_t leaf, double t) { leaf_time_[leaf] = t; }
  void build() {
    build_groups(0, groups());
    build_upper();
  }
  // build() in two steps, so that disjoint ranges of the first can run on threads at once:
  // level 1 for groups [g0, g1) of four leaves, then the levels above.
  uint32_t groups() const { return levels_ > 1 ? count_[1] : 0; }
  void build_groups(uint32_t g0, uint32_t g1) {
    for (uint32_t k = g0; k < g1; ++k) nodes_[offset_[1] + k] = least_leaf_of_group(k);
  }
  void build_upper() {
    if (levels_ == 1) {
      single_ = Node{leaf_time_[0], 0, 0};
      return;
    }
    for (uint32_t lev = 2; lev < levels_; ++lev)
      for (uint32_t k = 0; k < count_[lev]; ++k) {
        const Node* c = &nodes_[offset_[lev - 1] + (size_t(k) << 2)];
        const Node* w = c;
        if (c[1].time < w->time) w = c + 1;
        if (c[2].time < w->time) w = c + 2;
        if (c[3].time < w->time) w = c + 3;
        nodes_[offset_[lev] + k] = *w;
      }
  }
  size_t bytes() const {
    return leaf_time_.capacity() * sizeof(double) + nodes_.capacity() * sizeof(Node);
  }

 private:
  struct alignas(16) Node {
    double time;
    uint32_t leaf, pad;
  };
  const Node& root() const { return levels_ > 1 ? nodes_[offset_[levels_ - 1]] : single_; }
  // The earliest of leaves 4k .. 4k + 3, the first of equal times.
  Node least_leaf_of_group(uint32_t k) const {
    const double* c = &leaf_time_[size_t(k) << 2];
    uint32_t w = 0;
    double best = c[0];
    if (c[1] < best) best = c[1], w = 1;
    if (c[2] < best) best = c[2], w = 2;
    if (c[3] < best) best = c[3], w = 3;
    return Node{best, (k << 2) + w, 0};
  }
  static size_t pad4(size_t n) { return (n + 3) & ~size_t(3); }

  std::vector<uint32_t> count_;
  std::vector<size_t> offset_;
  uint32_t levels_ = 0;
  std::vector<double, detail::HugeAlloc<double>> leaf_time_;
  std::vector<Node, detail::HugeAlloc<Node>> nodes_;
  Node single_{kNever, 0, 0};
};

}  // namespace grangas
