#include "telenano/surface/sample_storage.hpp"

#include <sys/mman.h>

#include <array>
#include <cstdlib>
#include <mutex>
#include <type_traits>

// GCC says __SANITIZE_ADDRESS__; clang says __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define TELENANO_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TELENANO_ASAN 1
#endif
#endif
#if defined(TELENANO_ASAN)
#include <sanitizer/asan_interface.h>
#define TELENANO_POISON(p, n) ASAN_POISON_MEMORY_REGION(p, n)
#define TELENANO_UNPOISON(p, n) ASAN_UNPOISON_MEMORY_REGION(p, n)
#else
#define TELENANO_POISON(p, n) ((void)(p), (void)(n))
#define TELENANO_UNPOISON(p, n) ((void)(p), (void)(n))
#endif

namespace telenano::surface::detail {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t rounded_size(std::size_t bytes) noexcept { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

struct Kept {
  void* p = nullptr;
  std::size_t bytes = 0;  // rounded size of the block
};

// The kept blocks, most recently freed last. Trivially destructible, so that
// a map freed by another static's destructor at exit still finds it alive;
// blocks kept then are reachable from it, not leaks.
struct KeptBlocks {
  std::mutex mu;
  std::array<Kept, kKeptSampleBlocks> blocks{};
  std::size_t count = 0;
  std::size_t bytes = 0;
};
static_assert(std::is_trivially_destructible_v<KeptBlocks>);

KeptBlocks& kept() noexcept {
  static KeptBlocks k;
  return k;
}

// Takes block i out of k (the caller holds k.mu).
Kept remove_kept(KeptBlocks& k, std::size_t i) noexcept {
  const Kept b = k.blocks[i];
  for (std::size_t j = i + 1; j < k.count; ++j) k.blocks[j - 1] = k.blocks[j];
  --k.count;
  k.bytes -= b.bytes;
  return b;
}

// Returns a block taken out of k to the system (outside the lock).
void free_kept(const Kept& b) noexcept {
  TELENANO_UNPOISON(b.p, b.bytes);
  std::free(b.p);
}

void* take_kept(std::size_t rounded) noexcept {
  KeptBlocks& k = kept();
  const std::lock_guard lock(k.mu);
  for (std::size_t i = k.count; i-- > 0;) {
    if (k.blocks[i].bytes != rounded) continue;
    const Kept b = remove_kept(k, i);
    TELENANO_UNPOISON(b.p, b.bytes);
    return b.p;
  }
  return nullptr;
}
}  // namespace

void* allocate_samples(std::size_t bytes) {
  if (bytes < kLargeSampleBlock) return ::operator new(bytes);
  const std::size_t rounded = rounded_size(bytes);
  if (void* p = take_kept(rounded)) return p;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (p == nullptr) throw std::bad_alloc();
  ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure just means small pages
  return p;
}

void free_samples(void* p, std::size_t bytes) noexcept {
  if (p == nullptr) return;
  if (bytes < kLargeSampleBlock) {
    ::operator delete(p);
    return;
  }
  const std::size_t rounded = rounded_size(bytes);
  if (rounded > kKeptSampleBytes) {
    std::free(p);
    return;
  }
  // The pages may be reclaimed lazily; their content is never read again
  // before a reader overwrites it.
  ::madvise(p, rounded, MADV_FREE);
  TELENANO_POISON(p, rounded);
  std::array<Kept, kKeptSampleBlocks> evicted{};
  std::size_t n_evicted = 0;
  {
    KeptBlocks& k = kept();
    const std::lock_guard lock(k.mu);
    // Make room by dropping the oldest blocks.
    while (k.count > 0 && (k.count == kKeptSampleBlocks || k.bytes + rounded > kKeptSampleBytes))
      evicted[n_evicted++] = remove_kept(k, 0);
    k.blocks[k.count++] = Kept{p, rounded};
    k.bytes += rounded;
  }
  for (std::size_t i = 0; i < n_evicted; ++i) free_kept(evicted[i]);
}

std::size_t release_kept_samples() noexcept {
  std::array<Kept, kKeptSampleBlocks> all{};
  std::size_t n = 0, bytes = 0;
  {
    KeptBlocks& k = kept();
    const std::lock_guard lock(k.mu);
    n = k.count;
    bytes = k.bytes;
    for (std::size_t i = 0; i < n; ++i) all[i] = k.blocks[i];
    k.count = 0;
    k.bytes = 0;
  }
  for (std::size_t i = 0; i < n; ++i) free_kept(all[i]);
  return bytes;
}

std::size_t kept_sample_bytes() noexcept {
  KeptBlocks& k = kept();
  const std::lock_guard lock(k.mu);
  return k.bytes;
}

}  // namespace telenano::surface::detail
