// The kept blocks of large_array.h: one process-wide list, guarded by a mutex. It holds memory, not
// case state; a block goes back to whichever request of its size comes next.
#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <new>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "hypan/engine/core/large_array.h"

namespace hypan::engine {
namespace {

struct KeptBlock {
  char* data;
  std::size_t bytes;     // its size
  std::size_t resident;  // of which the leading ones still hold pages (the rest were given back)
};

struct KeptBlocks {
  std::mutex mutex;
  std::vector<KeptBlock> blocks;  // oldest first
  std::size_t bytes = 0;          // resident bytes kept
};

KeptBlocks& Kept() {
  static KeptBlocks* kept = new KeptBlocks;  // never destroyed: a static vector may free into it at exit
  return *kept;
}

// Gives back at least `bytes` resident bytes of the oldest kept blocks, or all there are (with the
// lock held): whole blocks, or the tail pages of one (returned to the system with MADV_DONTNEED,
// the block kept: reused, only its tail faults again), so that a small request does not cost the
// reuse of a large block.
void GiveBackOldest(KeptBlocks& k, std::size_t bytes) noexcept {
  std::size_t drop = 0, freed = 0;
  for (; drop < k.blocks.size() && freed < bytes; ++drop) {
    KeptBlock& b = k.blocks[drop];
    const std::size_t need = RoundUpToLargeBlock(bytes - freed);
#if defined(__linux__) && defined(MADV_DONTNEED)
    if (need < b.resident && madvise(b.data + (b.resident - need), need, MADV_DONTNEED) == 0) {
      b.resident -= need;
      freed += need;
      break;
    }
#endif
    std::free(b.data);
    freed += b.resident;
  }
  k.blocks.erase(k.blocks.begin(), k.blocks.begin() + static_cast<std::ptrdiff_t>(drop));
  k.bytes -= std::min(freed, k.bytes);
}

}  // namespace

void* AllocateLargeBlock(std::size_t bytes) {
  {
    KeptBlocks& k = Kept();
    const std::lock_guard lock(k.mutex);
    const auto it = std::find_if(k.blocks.rbegin(), k.blocks.rend(), [&](const auto& b) { return b.bytes == bytes; });
    if (it != k.blocks.rend()) {  // the most recently kept one: its pages are the likeliest still cached
      void* p = it->data;
      k.bytes -= it->resident;
      k.blocks.erase(std::next(it).base());
      return p;
    }
    // A fresh block replaces as many kept bytes, so that the kept and the live blocks together
    // never pass the most the live ones alone have held: the cache adds nothing to the peak.
    GiveBackOldest(k, bytes);
  }
  void* p = std::aligned_alloc(kLargeBlockAlign, bytes);
  if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  madvise(p, bytes, MADV_HUGEPAGE);  // advisory: ignored where unsupported
#endif
  return p;
}

void ReleaseLargeBlock(void* block, std::size_t bytes) noexcept {
  {
    KeptBlocks& k = Kept();
    const std::lock_guard lock(k.mutex);
    if (bytes <= kLargeBlockCacheBytes) {
      try {
        if (k.bytes + bytes > kLargeBlockCacheBytes)  // the oldest blocks make room
          GiveBackOldest(k, k.bytes + bytes - kLargeBlockCacheBytes);
        k.blocks.push_back({static_cast<char*>(block), bytes, bytes});
        k.bytes += bytes;
        block = nullptr;
      } catch (...) {  // no room to note it: free it below
      }
    }
  }
  std::free(block);
}

void TrimLargeBlockCache() noexcept {
  std::vector<KeptBlock> all;
  {
    KeptBlocks& k = Kept();
    const std::lock_guard lock(k.mutex);
    all.swap(k.blocks);
    k.bytes = 0;
  }
  for (const KeptBlock& b : all) std::free(b.data);
}

std::size_t KeptLargeBlockBytes() noexcept {
  KeptBlocks& k = Kept();
  const std::lock_guard lock(k.mutex);
  return k.bytes;
}

}  // namespace hypan::engine
