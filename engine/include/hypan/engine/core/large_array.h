#pragma once
// std::vector for the large arrays of the influence matrices and their domain-of-dependence
// pattern (tens to hundreds of MB at a few thousand panels). Blocks of 4 MiB and more are backed
// by transparent huge pages where the kernel grants them on request (madvise): first-touch page
// faults on 4 KiB pages cost a quarter of a steady case's time on the development VM.
// resize(n) leaves trivial elements uninitialised (no-argument construct is a no-op), so the
// OpenMP threads that fill an array touch its pages first and the kernel's zeroing of fresh pages
// runs on every core, not in the thread that allocates. Whoever resizes must write every element;
// assign(n, value) still initialises.
//
// Freed blocks are kept for reuse by a later request of the same size (large_block_cache.cpp):
// a sweep's cases, and the harmonic models of one Mach number, allocate the same arrays again, and
// on the development VM faulting fresh pages costs more than filling them (400 MB: 30-550 ms of
// kernel zeroing against 11-16 ms to write them once mapped).
#include <cstddef>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace hypan::engine {

// A block of `bytes` (a multiple of 2 MiB), huge-page advised: a kept block of exactly that size,
// else a fresh one, for which as many kept bytes are given back to the system, the oldest first
// (whole blocks, or the tail pages of one), so the kept and the live blocks together never exceed
// the most the live ones have held. Throws std::bad_alloc.
void* AllocateLargeBlock(std::size_t bytes);
// Keeps the block for reuse, the oldest kept bytes given back to hold at most
// kLargeBlockCacheBytes; a larger block is freed.
void ReleaseLargeBlock(void* block, std::size_t bytes) noexcept;
// Returns every kept block to the system.
void TrimLargeBlockCache() noexcept;
// The bytes kept now.
std::size_t KeptLargeBlockBytes() noexcept;
inline constexpr std::size_t kLargeBlockCacheBytes = std::size_t{512} << 20;
// Large blocks' alignment and size granule: a transparent huge page.
inline constexpr std::size_t kLargeBlockAlign = std::size_t{2} << 20;
inline constexpr std::size_t RoundUpToLargeBlock(std::size_t bytes) {
  return (bytes + kLargeBlockAlign - 1) / kLargeBlockAlign * kLargeBlockAlign;
}

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kThreshold = std::size_t{4} << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kThreshold) return std::allocator<T>().allocate(n);
    return static_cast<T*>(AllocateLargeBlock(RoundUpToLargeBlock(bytes)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kThreshold)
      std::allocator<T>().deallocate(p, n);
    else
      ReleaseLargeBlock(p, RoundUpToLargeBlock(bytes));
  }
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    if constexpr (!(std::is_trivially_copyable_v<U> && std::is_trivially_destructible_v<U>))
      ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using LargeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace hypan::engine
