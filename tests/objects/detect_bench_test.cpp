// The generated scans (detect_bench.cpp) against next-wave-notes B.2.
#include <cmath>
#include <cstddef>

#include <gtest/gtest.h>

#include "detect_fixtures.hpp"

namespace telenano::objects {
namespace {

using namespace testing;

// The image's width along the row through the centre: the span of the
// samples above the substrate [m].
double row_width_bench(const surface::HeightMap& m, std::size_t row) {
  std::size_t first = m.xres, last = 0;
  for (std::size_t c = 0; c < m.xres; ++c)
    if (m.at(row, c) > 1e-12) {
      first = std::min(first, c);
      last = std::max(last, c);
    }
  return static_cast<double>(last - first + 1) * m.dx();
}

TEST(DetectBench, ASpheresImageIsTwoRadiiHighAndAsWideAsB2Says) {
  // B.2's numerical checks: r = 5, R = 20 and r = R = 10 give 40 (units of 4 nm pixels here: 0.25 nm).
  for (const auto& [r, tip] : {std::pair{5e-9, 20e-9}, std::pair{10e-9, 10e-9}, std::pair{20e-9, 5e-9}}) {
    const double px = 0.25e-9;
    const ImagedScan s = image_spheres(401, 401, 401 * px, 401 * px, {}, {{200.5 * px, 200.5 * px, r}}, tip, 0.0, 1);
    EXPECT_NEAR(s.map.at(200, 200), 2 * r, 1e-15) << r << " " << tip;
    EXPECT_NEAR(row_width_bench(s.map, 200), dilated_width(r, tip), 2 * px) << r << " " << tip;
  }
  EXPECT_NEAR(dilated_width(5e-9, 20e-9), 40e-9, 1e-15);
  EXPECT_NEAR(dilated_width(10e-9, 10e-9), 40e-9, 1e-15);
}

TEST(DetectBench, NoiseHasItsSigmaAndTheSeedRepeatsIt) {
  const ImagedScan a = image_spheres(128, 128, 128 * kPx, 128 * kPx, {}, {}, kTip, kNoise, 5);
  const ImagedScan b = image_spheres(128, 128, 128 * kPx, 128 * kPx, {}, {}, kTip, kNoise, 5);
  EXPECT_EQ(a.map.data, b.map.data);
  double sum2 = 0.0;
  for (const float z : a.map.data) sum2 += static_cast<double>(z) * z;
  EXPECT_NEAR(std::sqrt(sum2 / static_cast<double>(a.map.data.size())), kNoise, 0.02 * kNoise);
}

TEST(DetectBench, TheBenchScanHoldsAboutAThousandSeparateParticles) {
  const ImagedScan s = make_detect_bench_scan(1024, 1);
  EXPECT_NEAR(static_cast<double>(s.particles.size()), 1024.0 * 1024.0 / 16000.0, 1.0);
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    for (std::size_t j = i + 1; j < s.particles.size(); ++j) {
      const auto& p = s.particles[i];
      const auto& q = s.particles[j];
      EXPECT_GT(std::hypot(p.x - q.x, p.y - q.y),
                0.5 * (dilated_width(p.radius, s.tip_radius) + dilated_width(q.radius, s.tip_radius)));
    }
}

}  // namespace
}  // namespace telenano::objects
