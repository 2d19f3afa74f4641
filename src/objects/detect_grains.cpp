// The grains of a levelled scan: a threshold, then a watershed flooded from
// the top down, with a dynamic that keeps noise from splitting a particle
// and lets touching neighbours separate (detect_steps.hpp).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "detect_steps.hpp"

namespace telenano::objects::detail {
namespace {

// The 3 x 3 binomial mean (weights 1 2 1 by 1 2 1) around pixel (r, c),
// clipped to the map: the noise's sigma over 2.7, a peak kept sharper than
// by a flat mean.
float mean3x3_grain(const surface::HeightMap& m, std::size_t r, std::size_t c) {
  double sum = 0.0, weight = 0.0;
  for (int i = -1; i <= 1; ++i) {
    if ((i < 0 && r == 0) || (i > 0 && r + 1 == m.yres)) continue;
    for (int j = -1; j <= 1; ++j) {
      if ((j < 0 && c == 0) || (j > 0 && c + 1 == m.xres)) continue;
      const double w = (i == 0 ? 2.0 : 1.0) * (j == 0 ? 2.0 : 1.0);
      sum += w * m.at(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(r) + i),
                      static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + j));
      weight += w;
    }
  }
  return static_cast<float>(sum / weight);
}

struct FloodPixel {
  float s;          // smoothed height
  std::uint32_t p;  // mask entry
};

struct RegionSet {
  std::vector<std::uint32_t> parent;
  std::vector<float> peak;             // highest smoothed height of the region
  std::vector<std::uint32_t> peak_px;  // its pixel

  std::uint32_t find(std::uint32_t a) {
    while (parent[a] != a) {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
    return a;
  }
};

}  // namespace

Grains find_grains(const surface::HeightMap& m, double level, double dynamic) {
  Grains out;
  out.row_start.assign(m.yres + 1, 0);
  for (std::size_t r = 0; r < m.yres; ++r) {
    const surface::Sample* row = m.data.data() + r * m.xres;
    for (std::size_t c = 0; c < m.xres; ++c)
      if (row[c] > level) out.mask.push_back(static_cast<std::uint32_t>(r * m.xres + c));
    out.row_start[r + 1] = out.mask.size();
  }
  const std::size_t count = out.mask.size();
  std::vector<FloodPixel> order(count);
  for (std::size_t e = 0; e < count; ++e) {
    const std::uint32_t p = out.mask[e];
    order[e] = {mean3x3_grain(m, p / m.xres, p % m.xres), static_cast<std::uint32_t>(e)};
  }
  // Highest first; equal heights by pixel index (the entries are in pixel order).
  std::sort(order.begin(), order.end(),
            [](const FloodPixel& a, const FloodPixel& b) { return a.s > b.s || (a.s == b.s && a.p < b.p); });

  // rank[e]: entry e's position in `order` once flooded, -1 before.
  std::vector<std::int32_t> rank(count, -1);
  std::vector<std::uint32_t> region_of(count);
  RegionSet set;
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t p = out.mask[order[k].p];
    const std::size_t r = p / m.xres, c = p % m.xres;
    std::uint32_t roots[8];
    int nroots = 0;
    std::int32_t best_rank = -1;
    for (int dr = -1; dr <= 1; ++dr) {
      if ((dr < 0 && r == 0) || (dr > 0 && r + 1 == m.yres)) continue;
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || (dc < 0 && c == 0) || (dc > 0 && c + 1 == m.xres)) continue;
        const std::ptrdiff_t e = out.entry(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(r) + dr),
                                           static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + dc), m.xres);
        if (e < 0) continue;
        const std::int32_t q = rank[static_cast<std::size_t>(e)];
        if (q < 0) continue;
        if (best_rank < 0 || q < best_rank) best_rank = q;
        const std::uint32_t root = set.find(region_of[static_cast<std::size_t>(q)]);
        if (std::find(roots, roots + nroots, root) == roots + nroots) roots[nroots++] = root;
      }
    }
    rank[order[k].p] = static_cast<std::int32_t>(k);
    if (nroots == 0) {
      const auto id = static_cast<std::uint32_t>(set.parent.size());
      set.parent.push_back(id);
      set.peak.push_back(order[k].s);
      set.peak_px.push_back(p);
      region_of[k] = id;
      continue;
    }
    // The highest region survives; a lower one joins it unless its peak
    // stands more than `dynamic` above this meeting point.
    std::uint32_t top = roots[0];
    for (int i = 1; i < nroots; ++i)
      if (set.peak[roots[i]] > set.peak[top] || (set.peak[roots[i]] == set.peak[top] && roots[i] < top)) top = roots[i];
    for (int i = 0; i < nroots; ++i)
      if (roots[i] != top && set.peak[roots[i]] - order[k].s < dynamic) set.parent[roots[i]] = top;
    // The pixel drains to its highest neighbour's region.
    region_of[k] = set.find(region_of[static_cast<std::size_t>(best_rank)]);
  }

  // The surviving regions, large enough, numbered by their peak pixel.
  std::vector<std::int32_t> grain_of_root(set.parent.size(), -1);
  std::vector<std::size_t> area(set.parent.size(), 0);
  for (std::size_t k = 0; k < count; ++k) ++area[set.find(region_of[k])];
  std::vector<std::uint32_t> roots;
  for (std::uint32_t id = 0; id < set.parent.size(); ++id)
    if (set.parent[id] == id && area[id] >= kMinGrainPixels) roots.push_back(id);
  std::sort(roots.begin(), roots.end(),
            [&](std::uint32_t a, std::uint32_t b) { return set.peak_px[a] < set.peak_px[b]; });
  out.grains.resize(roots.size());
  for (std::size_t i = 0; i < roots.size(); ++i) {
    grain_of_root[roots[i]] = static_cast<std::int32_t>(i);
    Grain& g = out.grains[i];
    g.peak = set.peak_px[roots[i]];
    g.row0 = m.yres;
    g.col0 = m.xres;
  }
  out.label.assign(count, -1);
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t e = order[k].p, p = out.mask[e];
    const std::int32_t gi = grain_of_root[set.find(region_of[k])];
    out.label[e] = gi;
    if (gi < 0) continue;
    Grain& g = out.grains[static_cast<std::size_t>(gi)];
    const std::size_t r = p / m.xres, c = p % m.xres;
    ++g.pixels;
    g.row0 = std::min(g.row0, r);
    g.row1 = std::max(g.row1, r);
    g.col0 = std::min(g.col0, c);
    g.col1 = std::max(g.col1, c);
  }
  return out;
}

}  // namespace telenano::objects::detail
