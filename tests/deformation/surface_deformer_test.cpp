#include "telenano/deformation/surface_deformer.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"
#include "telenano/core/error.hpp"
#include "telenano/deformation/elastic_reference.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::deformation {
namespace {

// v as a float sample stores it: the deformer computes in double, rounds once.
double stored(double v) { return static_cast<double>(static_cast<surface::Sample>(v)); }

// A rough 256 x 256 scan over 512 nm (2 nm pixels): every test sees a
// non-trivial scan, so "restored" cannot pass by writing zeros.
surface::HeightMap rough_scan() {
  surface::RoughParams p;
  p.xres = p.yres = 256;
  p.xreal = p.yreal = 512e-9;
  p.rms = 1e-9;
  p.correlation_length = 10e-9;
  return surface::make_rough(p);
}

// Contact at the centre of pixel (row, col).
TipContact at_pixel(const surface::HeightMap& m, std::size_t row, std::size_t col, double depth = 2e-9,
                    double a = 5e-9) {
  return {m.x_of_col(col), m.y_of_row(row), depth, a};
}

// Pixels where two maps differ, and whether they all lie in `rect`.
bool differences_inside(const surface::HeightMap& a, const surface::HeightMap& b, const PixelRect& rect) {
  for (std::size_t r = 0; r < a.yres; ++r)
    for (std::size_t c = 0; c < a.xres; ++c)
      if (a.at(r, c) != b.at(r, c) &&
          !(r >= rect.row0 && r < rect.row0 + rect.rows && c >= rect.col0 && c < rect.col0 + rect.cols))
        return false;
  return true;
}

TEST(SurfaceDeformer, ContactPixelIsScanMinusD0) {
  SurfaceDeformer d(rough_scan(), {});
  const TipContact c = at_pixel(d.scan(), 100, 37);
  d.touch(c);
  EXPECT_EQ(d.deformed().at(100, 37), stored(d.scan().at(100, 37) - 2e-9));
  EXPECT_EQ(d.spread_per_contact_radius(), kSpreadPerContactRadius);
}

TEST(SurfaceDeformer, PatchMatchesTheFullGridReference) {
  SurfaceDeformer d(rough_scan(), {});
  const TipContact c{201.3e-9, 77.7e-9, 3e-9, 6e-9};
  const DeformationUpdate u = d.touch(c);
  ASSERT_FALSE(u.written.empty());
  EXPECT_FALSE(u.capped);
  surface::HeightMap full = d.scan();
  apply_rules_full(d.scan(), d.rules(), full);
  // Inside the patch the update is the reference bit for bit; outside it
  // only the cutoff's exp(-cutoff^2) tail is missing.
  const PixelRect& p = u.written;
  double worst_outside = 0.0;
  for (std::size_t r = 0; r < full.yres; ++r)
    for (std::size_t col = 0; col < full.xres; ++col) {
      const bool in = r >= p.row0 && r < p.row0 + p.rows && col >= p.col0 && col < p.col0 + p.cols;
      if (in) {
        EXPECT_EQ(d.deformed().at(r, col), full.at(r, col));
      } else {
        EXPECT_EQ(d.deformed().at(r, col), d.scan().at(r, col));
        worst_outside = std::max(worst_outside, std::abs(full.at(r, col) - d.scan().at(r, col)));
      }
    }
  EXPECT_LE(worst_outside, std::exp(-9.0) * c.depth);
  EXPECT_GT(worst_outside, 0.0);
  // The patch spans cutoff * q on each side: 3 * 1.5887 * 6 nm = 28.6 nm = 14 px.
  EXPECT_NEAR(static_cast<double>(p.cols), 2 * 28.6 / 2, 1.5);
  EXPECT_NEAR(static_cast<double>(p.rows), 2 * 28.6 / 2, 1.5);
}

TEST(SurfaceDeformer, ElasticRecoveryRestoresTheScanExactly) {
  SurfaceDeformer d(rough_scan(), {});
  const surface::HeightMap scan = d.scan();
  DeformationUpdate prev;
  for (int i = 0; i < 50; ++i) {  // a tip sliding and pressing harder
    const TipContact c{100e-9 + 4e-9 * i, 300e-9 - 1.3e-9 * i, 0.1e-9 * (i + 1), 2e-9 + 0.1e-9 * i};
    const DeformationUpdate u = d.touch(c);
    // The dirty rectangles cover every change.
    EXPECT_EQ(u.restored.row0, prev.written.row0);
    EXPECT_EQ(u.restored.pixels(), prev.written.pixels());
    prev = u;
    // Only the current dent is on the surface: a fresh deformer agrees.
    if (i % 10 == 9) {
      SurfaceDeformer fresh(scan, {});
      fresh.touch(c);
      EXPECT_EQ(fresh.deformed().data, d.deformed().data);
      EXPECT_TRUE(differences_inside(d.deformed(), scan, u.written));
    }
  }
  const DeformationUpdate u = d.release();
  EXPECT_EQ(u.restored.pixels(), prev.written.pixels());
  EXPECT_FALSE(d.in_contact());
  EXPECT_EQ(d.deformed().data, scan.data);
  // Touching without indenting is a release too.
  d.touch(at_pixel(scan, 10, 10));
  d.touch(at_pixel(scan, 10, 10, 0.0));
  EXPECT_EQ(d.deformed().data, scan.data);
}

TEST(SurfaceDeformer, PlasticMarksStayAndDoNotDeepenOnRepeat) {
  DeformerParams p;
  p.recovery = Recovery::kPlastic;
  SurfaceDeformer d(rough_scan(), p);
  const TipContact a = at_pixel(d.scan(), 60, 60), b = at_pixel(d.scan(), 180, 190);
  d.touch(a);
  const DeformationUpdate ub = d.touch(b);
  EXPECT_TRUE(ub.restored.empty());
  d.release();
  EXPECT_EQ(d.deformed().at(60, 60), stored(d.scan().at(60, 60) - 2e-9));
  EXPECT_EQ(d.deformed().at(180, 190), stored(d.scan().at(180, 190) - 2e-9));
  const surface::HeightMap marked = d.deformed();
  d.touch(a);  // same place, same depth: min() leaves it as it was
  EXPECT_EQ(d.deformed().data, marked.data);
  // A scratch: overlapping dents merge to the deeper of the two.
  const DeformationUpdate us = d.touch({a.x0 + 3e-9, a.y0, 1e-9, 5e-9});
  EXPECT_EQ(d.deformed().at(60, 60), stored(d.scan().at(60, 60) - 2e-9));
  const surface::HeightMap& z = d.deformed();
  int deeper_new = 0;
  ASSERT_LT(us.written.col0 + us.written.cols, 80u);
  for (std::size_t col = us.written.col0; col < us.written.col0 + us.written.cols; ++col) {
    const double fresh = z.at(60, col) == marked.at(60, col) ? 0.0 : 1.0;
    const double expect = std::min(marked.at(60, col),
                                   stored(d.scan().at(60, col) + rule_output(d.rules(), z.x_of_col(col), z.y_of_row(60))));
    EXPECT_EQ(z.at(60, col), expect) << col;
    deeper_new += static_cast<int>(fresh);
  }
  EXPECT_GT(deeper_new, 0);  // the scratch did extend the mark
  d.reset();
  EXPECT_EQ(d.deformed().data, d.scan().data);
}

TEST(SurfaceDeformer, PatchIsCappedAndSaysSo) {
  DeformerParams p;
  p.max_patch_half_width = 8;
  SurfaceDeformer d(rough_scan(), p);
  const DeformationUpdate u = d.touch(at_pixel(d.scan(), 128, 128, 2e-9, 40e-9));
  EXPECT_TRUE(u.capped);
  EXPECT_EQ(u.written.rows, 17u);
  EXPECT_EQ(u.written.cols, 17u);
  EXPECT_EQ(d.capped_updates(), 1u);
}

TEST(SurfaceDeformer, ContactsAtAndOffTheEdgeAreClipped) {
  SurfaceDeformer d(rough_scan(), {});
  const DeformationUpdate u = d.touch({0.0, 0.0, 1e-9, 5e-9});  // bottom-left corner of S
  EXPECT_FALSE(u.written.empty());
  EXPECT_EQ(u.written.col0, 0u);
  EXPECT_EQ(u.written.row0 + u.written.rows, 256u);  // the bottom row is the last one
  const DeformationUpdate far = d.touch({1e300, -1e300, 1e-9, 5e-9});
  EXPECT_TRUE(far.written.empty());
  EXPECT_EQ(d.deformed().data, d.scan().data);
}

TEST(SurfaceDeformer, NonFiniteInputChangesNothing) {
  SurfaceDeformer d(rough_scan(), {});
  d.touch(at_pixel(d.scan(), 50, 50));
  const surface::HeightMap before = d.deformed();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(d.touch({nan, 1e-7, 1e-9, 1e-9}).ignored);
  EXPECT_TRUE(d.touch({1e-7, 1e-7, std::numeric_limits<double>::infinity(), 1e-9}).ignored);
  EXPECT_TRUE(d.touch({1e-7, 1e-7, 1e-9, nan}).ignored);
  EXPECT_EQ(d.ignored_inputs(), 3u);
  EXPECT_EQ(d.deformed().data, before.data);
  EXPECT_TRUE(d.in_contact());
}

TEST(SurfaceDeformer, UpdatesAllocateNothing) {
  ASSERT_TRUE(alloc_hook_installed());
  for (Recovery mode : {Recovery::kElastic, Recovery::kPlastic}) {
    DeformerParams p;
    p.recovery = mode;
    SurfaceDeformer d(rough_scan(), p);
    double sink = 0.0;
    AllocationGuard guard;
    for (int i = 0; i < 200; ++i) {
      const DeformationUpdate u = d.touch({2.5e-9 * i, 256e-9, 1e-9, 1e-9 + 0.2e-9 * i});
      sink += static_cast<double>(u.written.pixels());
      if (i % 17 == 0) d.release();
    }
    EXPECT_EQ(guard.count(), 0u);
    EXPECT_GT(sink, 0.0);
  }
}

TEST(SurfaceDeformer, SetupNamesTheBadParameter) {
  auto expect_param = [](const DeformerParams& p, const char* name) {
    try {
      SurfaceDeformer d(rough_scan(), p);
      ADD_FAILURE() << "no throw for " << name;
    } catch (const InvalidParameter& e) {
      EXPECT_EQ(e.parameter(), name);
    }
  };
  DeformerParams p;
  p.spread_per_contact_radius = -1.0;
  expect_param(p, "spread_per_contact_radius");
  p = {};
  p.min_spread_pixels = 0.0;
  expect_param(p, "min_spread_pixels");
  p = {};
  p.cutoff_spreads = 0.5;
  expect_param(p, "cutoff_spreads");
  p = {};
  p.max_patch_half_width = 0;
  expect_param(p, "max_patch_half_width");
  surface::HeightMap bad = rough_scan();
  bad.z_unit.assign(1, 'V');  // not = "V": GCC 12 -O3 reports a false -Wrestrict there
  EXPECT_THROW(SurfaceDeformer(bad, {}), InvalidParameter);
  bad = rough_scan();
  bad.data[5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SurfaceDeformer(bad, {}), InvalidParameter);
}

}  // namespace
}  // namespace telenano::deformation
