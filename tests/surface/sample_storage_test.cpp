#include "telenano/surface/sample_storage.hpp"

#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

#include "telenano/surface/height_map.hpp"

namespace telenano::surface {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

TEST(SampleStorage, LargeBlocksAreHugePageAligned) {
  detail::release_kept_samples();
  void* p = detail::allocate_samples(5 * kMiB);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % (2 * kMiB), 0u);
  std::memset(p, 1, 5 * kMiB);  // all of it is ours
  detail::free_samples(p, 5 * kMiB);
  detail::release_kept_samples();
}

// A map freed and one of the same size read next: the second gets the first's
// storage back, already mapped; a different size does not take it.
TEST(SampleStorage, AFreedMapsBlockIsHandedToTheNextMapOfItsSize) {
  detail::release_kept_samples();
  const Sample* first = nullptr;
  {
    HeightMap a = make_height_map(1024, 1024, 1e-6, 1e-6);  // 4 MiB of samples
    first = a.data.data();
  }
  EXPECT_EQ(detail::kept_sample_bytes(), 4 * kMiB);
  {
    HeightMap other = make_height_map(2048, 1024, 1e-6, 1e-6);  // 8 MiB: not that block
    EXPECT_NE(other.data.data(), first);
    EXPECT_EQ(detail::kept_sample_bytes(), 4 * kMiB);
  }
  HeightMap b = make_height_map(1024, 1024, 1e-6, 1e-6);
  EXPECT_EQ(b.data.data(), first);
  // make_height_map zeroes its samples: the reused block holds no old data.
  for (std::size_t i = 0; i < b.data.size(); i += 4099) ASSERT_EQ(b.data[i], 0.0f) << i;
  EXPECT_EQ(detail::kept_sample_bytes(), 8 * kMiB);  // the 8 MiB map's block is kept now
  EXPECT_EQ(detail::release_kept_samples(), 8 * kMiB);
  EXPECT_EQ(detail::kept_sample_bytes(), 0u);
}

TEST(SampleStorage, AtMostTwoBlocksAreKeptTheNewestFirst) {
  detail::release_kept_samples();
  void* a = detail::allocate_samples(4 * kMiB);
  void* b = detail::allocate_samples(6 * kMiB);
  void* c = detail::allocate_samples(8 * kMiB);
  detail::free_samples(a, 4 * kMiB);
  detail::free_samples(b, 6 * kMiB);
  detail::free_samples(c, 8 * kMiB);  // the oldest (a) goes back to the system
  EXPECT_EQ(detail::kept_sample_bytes(), 14 * kMiB);
  EXPECT_EQ(detail::allocate_samples(8 * kMiB), c);
  void* b2 = detail::allocate_samples(6 * kMiB);
  EXPECT_EQ(b2, b);
  EXPECT_EQ(detail::kept_sample_bytes(), 0u);
  detail::free_samples(c, 8 * kMiB);
  detail::free_samples(b2, 6 * kMiB);
  EXPECT_EQ(detail::release_kept_samples(), 14 * kMiB);
}

TEST(SampleStorage, SmallAndHugeBlocksAreNotKept) {
  detail::release_kept_samples();
  void* small = detail::allocate_samples(kMiB);
  detail::free_samples(small, kMiB);
  EXPECT_EQ(detail::kept_sample_bytes(), 0u);
  // Above the byte budget (1 GiB): freed at once. Allocation reserves
  // address space; only the touched page is backed.
  const std::size_t big = detail::kKeptSampleBytes + 2 * kMiB;
  auto* p = static_cast<unsigned char*>(detail::allocate_samples(big));
  p[0] = 1;
  detail::free_samples(p, big);
  EXPECT_EQ(detail::kept_sample_bytes(), 0u);
  detail::free_samples(nullptr, 8 * kMiB);  // a no-op, like delete of null
  EXPECT_EQ(detail::kept_sample_bytes(), 0u);
}

}  // namespace
}  // namespace telenano::surface
