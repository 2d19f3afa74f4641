#include "telenano/viewer/height_pyramid.hpp"

#include <algorithm>

#include "telenano/core/error.hpp"

namespace telenano::viewer {
namespace {

// Largest texture side the renderer asks for; GL 3.3 guarantees 1024 and
// llvmpipe gives 16384, so the renderer also checks GL_MAX_TEXTURE_SIZE [px].
constexpr std::size_t kMaxSide = std::size_t{1} << 15;

}  // namespace

void HeightPyramid::build(const surface::HeightMap& map, double z_ref) {
  if (map.xres > kMaxSide || map.yres > kMaxSide)
    throw InvalidParameter("surface.xres", static_cast<double>(std::max(map.xres, map.yres)),
                           "the viewer's height texture takes at most 32768 pixels per side");
  z_ref_ = z_ref;
  levels_.clear();
  Level base;
  base.w = static_cast<int>(map.xres);
  base.h = static_cast<int>(map.yres);
  base.texels.resize(map.xres * map.yres);
  levels_.push_back(std::move(base));
  while (levels_.back().w > 1 || levels_.back().h > 1) {
    const Level& prev = levels_.back();
    Level next;
    next.w = std::max(1, prev.w / 2);
    next.h = std::max(1, prev.h / 2);
    auto taps = [](int src, int dst) {
      std::vector<Taps> out(static_cast<std::size_t>(dst));
      for (int i = 0; i < dst; ++i) {
        // Footprint [i src, (i+1) src) in units of 1/dst source texels.
        const long lo = static_cast<long>(i) * src, hi = lo + src;
        Taps& t = out[static_cast<std::size_t>(i)];
        t.first = static_cast<std::int32_t>(lo / dst);
        for (long s = t.first; s * dst < hi && t.count < 4; ++s) {
          const long a = std::max(lo, s * dst), b = std::min(hi, (s + 1) * dst);
          t.weight[static_cast<std::size_t>(t.count++)] = static_cast<float>(b - a) / static_cast<float>(src);
        }
      }
      return out;
    };
    next.cols = taps(prev.w, next.w);
    next.rows = taps(prev.h, next.h);
    next.texels.resize(static_cast<std::size_t>(next.w) * static_cast<std::size_t>(next.h));
    levels_.push_back(std::move(next));
  }
  LevelRects dirty;
  update(map, {0, 0, map.yres, map.xres}, dirty);
}

bool HeightPyramid::update(const surface::HeightMap& map, const deformation::PixelRect& rect,
                           LevelRects& dirty) noexcept {
  const Level& base = levels_.front();
  const std::size_t xres = static_cast<std::size_t>(base.w), yres = static_cast<std::size_t>(base.h);
  if (rect.empty() || rect.row0 >= yres || rect.col0 >= xres || map.xres != xres || map.yres != yres) {
    return false;
  }
  const std::size_t rows = std::min(rect.rows, yres - rect.row0), cols = std::min(rect.cols, xres - rect.col0);
  // Scan rows row0 .. row0+rows-1 (from the top) are texture rows
  // yres-row0-rows .. yres-row0-1 (from the bottom).
  TexelRect r{static_cast<int>(rect.col0), static_cast<int>(yres - rect.row0 - rows), static_cast<int>(cols),
              static_cast<int>(rows)};
  float* out = levels_.front().texels.data();
  for (int j = r.y; j < r.y + r.h; ++j) {
    const surface::Sample* src = map.data.data() + (yres - 1 - static_cast<std::size_t>(j)) * xres;
    float* dst = out + static_cast<std::size_t>(j) * xres;
    for (int i = r.x; i < r.x + r.w; ++i) dst[i] = static_cast<float>(src[i] - z_ref_);
  }
  dirty[0] = r;
  for (int k = 1; k < levels(); ++k) {
    const Level& prev = levels_[static_cast<std::size_t>(k - 1)];
    const Level& cur = levels_[static_cast<std::size_t>(k)];
    // Texel i of level k reads source texels of [i W/w, (i+1) W/w): it
    // depends on [x0, x1) iff i W < x1 w and (i+1) W > x0 w.
    auto span = [](int lo, int hi, int src, int dst, int& first, int& count) {
      const long a = static_cast<long>(lo) * dst / src;
      const long b = (static_cast<long>(hi) * dst + src - 1) / src;  // one past the last
      first = static_cast<int>(a);
      count = static_cast<int>(std::min<long>(b, dst) - a);
    };
    TexelRect next;
    span(r.x, r.x + r.w, prev.w, cur.w, next.x, next.w);
    span(r.y, r.y + r.h, prev.h, cur.h, next.y, next.h);
    reduce(k, next);
    dirty[static_cast<std::size_t>(k)] = next;
    r = next;
  }
  return true;
}

void HeightPyramid::reduce(int level, const TexelRect& r) noexcept {
  const Level& prev = levels_[static_cast<std::size_t>(level - 1)];
  Level& cur = levels_[static_cast<std::size_t>(level)];
  const float* src = prev.texels.data();
  const std::size_t sw = static_cast<std::size_t>(prev.w);
  for (int j = r.y; j < r.y + r.h; ++j) {
    const Taps& ty = cur.rows[static_cast<std::size_t>(j)];
    float* dst = cur.texels.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(cur.w);
    for (int i = r.x; i < r.x + r.w; ++i) {
      const Taps& tx = cur.cols[static_cast<std::size_t>(i)];
      float sum = 0.0f;
      for (int a = 0; a < ty.count; ++a) {
        const float* row = src + static_cast<std::size_t>(ty.first + a) * sw + static_cast<std::size_t>(tx.first);
        float line = 0.0f;
        for (int b = 0; b < tx.count; ++b) line += tx.weight[static_cast<std::size_t>(b)] * row[b];
        sum += ty.weight[static_cast<std::size_t>(a)] * line;
      }
      dst[i] = sum;
    }
  }
}

}  // namespace telenano::viewer
