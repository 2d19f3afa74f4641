// Storage of a height map's samples: large blocks are 2 MiB-aligned, advised
// for transparent huge pages, and kept for reuse when a map is freed.
//
// Why: a fresh 64 MiB map (a 4096 x 4096 scan) costs the kernel ~4 ms of
// page faults and zeroing (32 THP faults), as much as reading the .gsf into
// it. A program that reloads a scan (the GUI's Apply, a script converting
// files in turn) frees a map of the same size just before it reads the next
// one, so the freed block is kept and handed back: the next read writes into
// memory that is already mapped. Kept blocks are marked MADV_FREE, so under
// memory pressure the kernel may still take their pages back (they then read
// as zeros and fault again on the next write); under AddressSanitizer they are
// poisoned, so a use after free is still reported.
#pragma once

#include <cstddef>
#include <new>
#include <utility>

namespace telenano::surface::detail {

// Blocks at or above this size [bytes] are huge-page aligned and kept on free.
inline constexpr std::size_t kLargeSampleBlock = std::size_t{4} << 20;
// At most this many freed blocks, and this many bytes in all, are kept.
inline constexpr std::size_t kKeptSampleBlocks = 2;
inline constexpr std::size_t kKeptSampleBytes = std::size_t{1} << 30;

// Thread-safe (a mutex guards the kept blocks); not real-time safe.
void* allocate_samples(std::size_t bytes);
void free_samples(void* p, std::size_t bytes) noexcept;

// Frees every kept block; returns the bytes released.
std::size_t release_kept_samples() noexcept;
// Bytes currently kept for reuse.
std::size_t kept_sample_bytes() noexcept;

// An allocator that also leaves samples uninitialised on resize: a reader
// fills every sample anyway, and zeroing a 64 MiB map first would cost a pass.
template <class T>
struct SampleAllocator {
  using value_type = T;
  SampleAllocator() noexcept = default;
  template <class U>
  SampleAllocator(const SampleAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_samples(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { free_samples(p, n * sizeof(T)); }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (sizeof...(Args) == 0) {
      ::new (static_cast<void*>(p)) U;
    } else {
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
  }
  template <class U>
  bool operator==(const SampleAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace telenano::surface::detail
