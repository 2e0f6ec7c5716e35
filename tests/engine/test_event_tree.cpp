// The event calendar (engine/event_tree.hpp) against a linear scan: after every update the
// root must be the least (time, leaf) pair, ties to the lowest leaf (the calendar order is
// then a function of the event times alone, which the bit-for-bit claims rest on), and carry
// that leaf's word (the partner the event loop fetches ahead).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "engine/event_tree.hpp"

namespace grangas {
namespace {

using Leaf = EventTree::Leaf;

// The root the tree must show: the first leaf of the least time (kNever if all are).
uint32_t least(const std::vector<Leaf>& e) {
  uint32_t w = 0;
  for (uint32_t k = 1; k < e.size(); ++k)
    if (e[k].time < e[w].time) w = k;
  return w;
}

void expect_root(const EventTree& tree, const std::vector<Leaf>& e, const char* when) {
  const uint32_t w = least(e);
  ASSERT_EQ(tree.top(), w) << when;
  ASSERT_EQ(tree.top_time(), e[w].time) << when;
  ASSERT_EQ(tree.top_aux(), e[w].aux) << when;
}

// Sizes around the levels' edges (1, a single leaf; the level count changes between 2 4^k
// and 2 4^k + 1 leaves; odd sizes lack a last sibling), times drawn from a few values so that
// ties are common, updates that keep, raise and lower the root.
TEST(EventTree, RootIsTheLeastTimeTheFirstLeafOfItAndItsWord) {
  std::mt19937_64 rng(20261222);
  for (uint32_t n : {1u, 2u, 3u, 4u, 5u, 8u, 9u, 17u, 32u, 33u, 128u, 129u, 1000u, 2048u, 2049u}) {
    SCOPED_TRACE(n);
    EventTree tree;
    tree.resize(n);
    std::vector<Leaf> e(n, Leaf{EventTree::kNever, 0});
    expect_root(tree, e, "fresh");
    std::uniform_int_distribution<uint32_t> leaf(0, n - 1), value(0, 7), word(0, 1u << 30);
    auto draw_time = [&] {
      const uint32_t v = value(rng);
      return v == 7 ? EventTree::kNever : 0.25 * v;
    };
    // A bulk load (as the batch does), then single updates (as the event loop does); the tree
    // reads each leaf from the caller, a changed one with its sibling.
    for (uint32_t k = 0; k < n; ++k) e[k] = Leaf{draw_time(), word(rng)};
    const auto leaf_of = [&](uint32_t k) { return e[k]; };
    tree.build(leaf_of);
    expect_root(tree, e, "built");
    if (HasFatalFailure()) return;
    for (int step = 0; step < 4000; ++step) {
      // Half of the updates hit the root's own leaf, as the event loop's do.
      const uint32_t k = step % 2 ? tree.top() : leaf(rng);
      // Sometimes the time it had with a new word: the word alone must still propagate.
      e[k] = Leaf{step % 7 == 0 ? e[k].time : draw_time(), word(rng)};
      tree.update(k, leaf_of);
      expect_root(tree, e, "updated");
      if (HasFatalFailure()) return;  // a wrong root may name a leaf past the end
    }
  }
}

}  // namespace
}  // namespace grangas
