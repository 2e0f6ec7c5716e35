// engine/event_tree.hpp — the event calendar: a tournament tree, binary at the bottom and
// 4-ary above.
//
// One leaf per particle (its single pending event) plus one leaf for the system
// (kicks). The tree keeps no leaf times: the caller owns them (the engine's events) and
// gives them through leaf_of(leaf), read for a leaf and its sibling (2k and 2k + 1). The
// engine's events are 32 bytes, so a pair of siblings is one cache line, the one it has just
// written: an update reads no cold line for the bottom level. Above it each node keeps the
// earliest (time, leaf) below it; a node's four children are one aligned 64-byte line. An
// update walks one path (1 + log4 N/2 levels) and stops once an ancestor is unchanged; the
// next event is the root; a rebuild after a global kick is O(N).
// Each leaf also carries a word (`aux`; the engine gives the collision partner) that rides up
// with its time in the nodes' spare bytes, so the root names the next event's partner before
// the event itself is read, and the event loop fetches both particles' lines at once.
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
  struct Leaf {
    double time;
    uint32_t aux;
  };

  void resize(uint32_t leaves) {
    // Level 1: one node per pair of leaves; level k > 1: ceil(size(k-1) / 4) nodes; each
    // array padded to a multiple of 4 so that every group of 4 is complete.
    count_.assign(1, leaves);
    uint32_t c = (leaves + 1) / 2;
    count_.push_back(c);
    while (c > 1) {
      c = (c + 3) / 4;
      count_.push_back(c);
    }
    levels_ = uint32_t(count_.size());
    offset_.assign(levels_, 0);
    size_t total = 0;
    for (uint32_t k = 1; k < levels_; ++k) {
      offset_[k] = total;
      total += pad4(count_[k]);
    }
    nodes_.assign(total, Node{kNever, 0, 0});  // (aux 0 is a valid word: only a hint)
    // All leaves kNever, as build() would make them (the root is then leaf 0).
    for (uint32_t k = 0; k < count_[1]; ++k) nodes_[offset_[1] + k].leaf = 2 * k;
    build_upper();
  }
  // The one line an update of `leaf` reads that its caller has not just touched: its level-1
  // node's group (3.8 MB at the paper's N, so out of cache).
  void prefetch(uint32_t leaf) const { __builtin_prefetch(&nodes_[offset_[1] + (leaf >> 1)]); }
  uint32_t top() const { return root().leaf; }
  double top_time() const { return root().time; }
  uint32_t top_aux() const { return root().aux; }

  // Leaf `leaf` changed: its pair's node from leaf_of (of it and its sibling), then the path.
  template <class LeafOf>
  void update(uint32_t leaf, const LeafOf& leaf_of) {
    uint32_t k = leaf >> 1;
    {  // level 1 from the pair
      const Node best = pair_node(k, leaf_of);
      Node& nd = nodes_[offset_[1] + k];
      if (same(nd, best)) return;
      nd = best;
    }
    for (uint32_t lev = 2; lev < levels_; ++lev) {
      const Node* c = &nodes_[offset_[lev - 1] + (size_t(k >> 2) << 2)];
      k >>= 2;
      const Node* w = least_of_four(c);
      Node& nd = nodes_[offset_[lev] + k];
      if (same(nd, *w)) return;  // the rest of the path is unchanged
      nd = *w;
    }
  }
  // A rebuild in two steps, so that disjoint ranges of the first can run on threads at once:
  // the level-1 nodes of pairs [k0, k1) from leaf_of(leaf), then the levels above.
  uint32_t pairs() const { return count_[1]; }
  template <class LeafOf>
  void build_pairs(uint32_t k0, uint32_t k1, const LeafOf& leaf_of) {
    for (uint32_t k = k0; k < k1; ++k) nodes_[offset_[1] + k] = pair_node(k, leaf_of);
  }
  void build_upper() {
    for (uint32_t lev = 2; lev < levels_; ++lev)
      for (uint32_t k = 0; k < count_[lev]; ++k)
        nodes_[offset_[lev] + k] = *least_of_four(&nodes_[offset_[lev - 1] + (size_t(k) << 2)]);
  }
  template <class LeafOf>
  void build(const LeafOf& leaf_of) {
    build_pairs(0, pairs(), leaf_of);
    build_upper();
  }
  size_t bytes() const { return nodes_.capacity() * sizeof(Node); }

 private:
  struct alignas(16) Node {
    double time;
    uint32_t leaf, aux;
  };
  static bool same(const Node& a, const Node& b) {
    return a.time == b.time && a.leaf == b.leaf && a.aux == b.aux;
  }
  const Node& root() const { return nodes_[offset_[levels_ - 1]]; }  // after resize()
  // The earlier of leaves 2k and 2k + 1, the first of equal times (a missing 2k + 1: kNever).
  template <class LeafOf>
  Node pair_node(uint32_t k, const LeafOf& leaf_of) const {
    const Leaf a = leaf_of(2 * k);
    const Leaf b = 2 * k + 1 < count_[0] ? Leaf(leaf_of(2 * k + 1)) : Leaf{kNever, 0};
    return b.time < a.time ? Node{b.time, 2 * k + 1, b.aux} : Node{a.time, 2 * k, a.aux};
  }
  // The first of the earliest of four siblings.
  static const Node* least_of_four(const Node* c) {
    const Node* w = c;
    if (c[1].time < w->time) w = c + 1;
    if (c[2].time < w->time) w = c + 2;
    if (c[3].time < w->time) w = c + 3;
    return w;
  }
  static size_t pad4(size_t n) { return (n + 3) & ~size_t(3); }

  std::vector<uint32_t> count_;  // nodes per level; count_[0]: the leaves
  std::vector<size_t> offset_;
  uint32_t levels_ = 0;
  std::vector<Node, detail::HugeAlloc<Node>> nodes_;
};

}  // namespace grangas
