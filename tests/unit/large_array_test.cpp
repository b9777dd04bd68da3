// The large arrays' kept blocks (engine/core/large_array.h): a freed block serves the next request
// of its size, a fresh block gives back as many kept bytes, the cap gives back the oldest, and
// larger blocks are never kept. The blocks are never touched here, so they cost address space, not memory.
#include <gtest/gtest.h>

#include "hypan/engine/core/large_array.h"

namespace hypan::engine {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

TEST(LargeBlocks, AFreedBlockServesTheNextRequestOfItsSize) {
  TrimLargeBlockCache();
  void* a = AllocateLargeBlock(6 * kMiB);
  ReleaseLargeBlock(a, 6 * kMiB);
  EXPECT_EQ(KeptLargeBlockBytes(), 6 * kMiB);
  void* b = AllocateLargeBlock(6 * kMiB);
  EXPECT_EQ(b, a);
  EXPECT_EQ(KeptLargeBlockBytes(), 0u);
  ReleaseLargeBlock(b, 6 * kMiB);
  TrimLargeBlockCache();
  EXPECT_EQ(KeptLargeBlockBytes(), 0u);
}

// A request no kept block fits gives back at least as many kept bytes, the oldest first: whole
// blocks, then the tail pages of one, which stays kept. So the kept and the live blocks together
// never hold more than the live ones have at their most.
TEST(LargeBlocks, AFreshBlockGivesBackAsManyKeptBytes) {
  TrimLargeBlockCache();
  void* a = AllocateLargeBlock(6 * kMiB);
  void* b = AllocateLargeBlock(6 * kMiB);
  void* c = AllocateLargeBlock(4 * kMiB);
  ReleaseLargeBlock(a, 6 * kMiB);
  ReleaseLargeBlock(b, 6 * kMiB);
  ReleaseLargeBlock(c, 4 * kMiB);
  EXPECT_EQ(KeptLargeBlockBytes(), 16 * kMiB);
  void* d = AllocateLargeBlock(8 * kMiB);  // a goes (6), then 2 MiB of b's pages
  EXPECT_EQ(KeptLargeBlockBytes(), 8 * kMiB);
  EXPECT_EQ(AllocateLargeBlock(4 * kMiB), c);
  EXPECT_EQ(AllocateLargeBlock(6 * kMiB), b);  // still whole as memory: its tail faults afresh
  EXPECT_EQ(KeptLargeBlockBytes(), 0u);
  static_cast<char*>(b)[6 * kMiB - 1] = 1;  // the given-back tail is usable memory again
  ReleaseLargeBlock(b, 6 * kMiB);
  ReleaseLargeBlock(c, 4 * kMiB);
  ReleaseLargeBlock(d, 8 * kMiB);
  TrimLargeBlockCache();
}

TEST(LargeBlocks, TheCapGivesBackTheOldestAndLargerBlocksAreNeverKept) {
  TrimLargeBlockCache();
  const std::size_t third = RoundUpToLargeBlock(kLargeBlockCacheBytes / 3);
  void* a = AllocateLargeBlock(third);
  void* b = AllocateLargeBlock(third);
  void* c = AllocateLargeBlock(third);
  ReleaseLargeBlock(a, third);
  ReleaseLargeBlock(b, third);
  ReleaseLargeBlock(c, third);  // three thirds (rounded up) pass the cap: a gives back the excess
  EXPECT_EQ(KeptLargeBlockBytes(), kLargeBlockCacheBytes);
  EXPECT_EQ(AllocateLargeBlock(third), c);  // the most recent first
  EXPECT_EQ(AllocateLargeBlock(third), b);
  EXPECT_EQ(AllocateLargeBlock(third), a);
  EXPECT_EQ(KeptLargeBlockBytes(), 0u);
  for (void* p : {a, b, c}) ReleaseLargeBlock(p, third);
  TrimLargeBlockCache();

  const std::size_t huge = kLargeBlockCacheBytes + 2 * kMiB;
  ReleaseLargeBlock(AllocateLargeBlock(huge), huge);
  EXPECT_EQ(KeptLargeBlockBytes(), 0u);
}

TEST(LargeBlocks, VectorsReuseTheBlocksOfFreedVectors) {
  TrimLargeBlockCache();
  const std::size_t n = 5 * kMiB / sizeof(double);  // above the 4 MiB threshold
  const double* first = nullptr;
  {
    LargeVector<double> v(n);
    first = v.data();
  }
  LargeVector<double> w(n);
  EXPECT_EQ(w.data(), first);
  LargeVector<double> small(1000);  // below the threshold: the ordinary allocator
  EXPECT_EQ(KeptLargeBlockBytes(), 0u);
}

}  // namespace
}  // namespace hypan::engine
