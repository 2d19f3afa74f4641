#include "telenano/objects/spatial_grid.hpp"

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::objects {
namespace {

// The grid's query returns exactly the points within r that a brute-force
// scan finds, for random scenes (fixed seed), after random moves and
// removals too, and visits only the 3 x 3 cells around a query of r <= cell.
TEST(SpatialGrid, ReturnsExactlyWhatABruteForceScanFinds) {
  const SceneArea area{0.0, 2e-6, 0.0, 1.5e-6};
  const std::size_t n = 3000;
  SpatialGrid grid(area, 60e-9, n);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> ux(0.0, 2e-6), uy(0.0, 1.5e-6), ur(0.0, 150e-9);
  std::vector<double> x(n), y(n);
  std::vector<bool> in(n, true);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
    grid.place(static_cast<std::uint32_t>(i), x[i], y[i]);
  }
  for (int round = 0; round < 3; ++round) {
    for (int q = 0; q < 300; ++q) {
      const double qx = ux(rng), qy = uy(rng), r = ur(rng);
      std::vector<std::uint32_t> got, want;
      const std::size_t cells = grid.for_each_near(qx, qy, r, [&](std::uint32_t id) { got.push_back(id); });
      for (std::size_t i = 0; i < n; ++i) {
        const double dx = x[i] - qx, dy = y[i] - qy;
        if (in[i] && dx * dx + dy * dy <= r * r) want.push_back(static_cast<std::uint32_t>(i));
      }
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, want) << round << " " << q;
      if (r <= grid.cell_size()) {
        EXPECT_LE(cells, 9u);
      }
    }
    // Move a third of the points a little or far, take some out.
    for (std::size_t i = 0; i < n; i += 3) {
      if (!in[i]) continue;  // place() would put it back
      x[i] = std::clamp(x[i] + (ur(rng) - 75e-9) * (round + 1), 0.0, 2e-6);
      y[i] = std::clamp(y[i] + (ur(rng) - 75e-9) * (round + 1), 0.0, 1.5e-6);
      grid.place(static_cast<std::uint32_t>(i), x[i], y[i]);
    }
    for (std::size_t i = 1 + static_cast<std::size_t>(round); i < n; i += 17) {
      in[i] = false;
      grid.remove(static_cast<std::uint32_t>(i));
    }
  }
  EXPECT_FALSE(grid.contains(1));
  EXPECT_TRUE(grid.contains(0));
}

TEST(SpatialGrid, RefusesBadSetupAndCapsTheCells) {
  EXPECT_THROW(SpatialGrid(SceneArea{0.0, 1e-6, 0.0, 1e-6}, 0.0, 4), InvalidParameter);
  EXPECT_THROW(SpatialGrid(SceneArea{0.0, 0.0, 0.0, 1e-6}, 1e-9, 4), InvalidParameter);
  // A 1 mm scan in 1 nm cells would be 1e12 cells: they grow.
  const SpatialGrid big(SceneArea{0.0, 1e-3, 0.0, 1e-3}, 1e-9, 4);
  EXPECT_LE(big.columns() * big.rows(), SpatialGrid::kMaxCells);
  EXPECT_GT(big.cell_size(), 1e-9);
}

}  // namespace
}  // namespace telenano::objects
