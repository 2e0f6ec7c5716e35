// core/random.hpp: RandomStream::below(n) takes the division for its rejection limit only when it
// can matter; its numbers must be those of the plain rejection method (limit computed on every
// draw), bit for bit, so that no kick pairing or DSMC run changed when it was introduced.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/random.hpp"

namespace grangas {
namespace {

// The plain method: reject while the low word of r n is below 2^32 mod n.
uint32_t below_reference(RandomStream& rng, uint32_t n) {
  const uint32_t limit = uint32_t(-n) % n;
  for (;;) {
    const uint64_t m = uint64_t(rng.next_u32()) * n;
    if (uint32_t(m) >= limit) return uint32_t(m >> 32);
  }
}

TEST(RandomStream, BelowEqualsThePlainRejectionMethod) {
  // Small n, powers of two (no rejection), and n near 2^32 and 2^31 + 1, where about half the
  // draws are rejected, so the redraw path runs thousands of times.
  const std::vector<uint32_t> ns = {
      1, 2, 3, 7, 1000, 477500, 1u << 20, (1u << 31) + 1, 3000000000u, 4294967295u};
  for (uint32_t n : ns) {
    RandomStream a(11, Stream::Test, 5, n), b(11, Stream::Test, 5, n);
    for (int k = 0; k < 20000; ++k) {
      const uint32_t x = a.below(n);
      ASSERT_EQ(x, below_reference(b, n)) << "n = " << n << ", draw " << k;
      ASSERT_LT(x, n);
    }
    EXPECT_EQ(a.next_u32(), b.next_u32()) << "the streams consumed different words, n = " << n;
  }
}

}  // namespace
}  // namespace grangas
