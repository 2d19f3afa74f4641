#include "telenano/surface/height_map.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "telenano/core/error.hpp"

namespace telenano::surface {

std::pair<double, double> HeightMap::z_range() const noexcept {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double v : data) {
    if (!std::isfinite(v)) continue;
    lo = v < lo ? v : lo;
    hi = v > hi ? v : hi;
  }
  if (lo > hi) return {0.0, 0.0};
  return {lo, hi};
}

void HeightMap::validate(std::string_view what) const {
  const auto field = [&](std::string_view f) { return fmt::format("{}.{}", what, f); };
  if (xres == 0 || xres > kMaxPixels) {
    throw InvalidParameter(field("xres"), static_cast<double>(xres), "must be in [1, 2^28]");
  }
  if (yres == 0 || yres > kMaxPixels / xres) {
    throw InvalidParameter(field("yres"), static_cast<double>(yres), "xres*yres must be in [1, 2^28]");
  }
  if (data.size() != xres * yres) {
    throw InvalidParameter(field("data.size"), static_cast<double>(data.size()),
                           fmt::format("must equal xres*yres = {}", xres * yres));
  }
  if (!(std::isfinite(xreal) && xreal > 0.0)) throw InvalidParameter(field("xreal"), xreal, "must be finite and > 0");
  if (!(std::isfinite(yreal) && yreal > 0.0)) throw InvalidParameter(field("yreal"), yreal, "must be finite and > 0");
  if (!std::isfinite(xoff)) throw InvalidParameter(field("xoff"), xoff, "must be finite");
  if (!std::isfinite(yoff)) throw InvalidParameter(field("yoff"), yoff, "must be finite");
}

HeightMap make_height_map(std::size_t xres, std::size_t yres, double xreal, double yreal) {
  HeightMap m;
  m.xres = xres;
  m.yres = yres;
  m.xreal = xreal;
  m.yreal = yreal;
  if (xres == 0 || xres > kMaxPixels) throw InvalidParameter("xres", static_cast<double>(xres), "must be in [1, 2^28]");
  if (yres == 0 || yres > kMaxPixels / xres) {
    throw InvalidParameter("yres", static_cast<double>(yres), "xres*yres must be in [1, 2^28]");
  }
  m.data.assign(xres * yres, 0.0);
  m.validate("height map");
  return m;
}

const HeightMap& SurfaceFile::channel(int id) const {
  for (const auto& c : channels) {
    if (c.id == id) return c;
  }
  std::string ids;
  for (const auto& c : channels) ids += fmt::format("{}{}", ids.empty() ? "" : ", ", c.id);
  throw InvalidParameter("channel", static_cast<double>(id), fmt::format("no such channel (the file has {})", ids));
}

SurfaceFile SurfaceFile::of_one(std::string_view format, HeightMap channel) {
  SurfaceFile f;
  f.format = std::string(format);
  f.channels.push_back(std::move(channel));
  return f;
}

std::size_t replace_non_finite(HeightMap& map, std::string_view file, std::string_view format) {
  double sum = 0.0;
  std::size_t finite = 0;
  for (double v : map.data) {
    if (std::isfinite(v)) {
      sum += v;
      ++finite;
    }
  }
  const std::size_t bad = map.data.size() - finite;
  if (bad == 0) return 0;
  if (finite == 0) {
    throw FormatError(file, format, fmt::format("channel '{}' has no finite value", map.title));
  }
  const double mean = sum / static_cast<double>(finite);
  for (Sample& v : map.data) {
    if (!std::isfinite(v)) v = static_cast<Sample>(mean);
  }
  map.metadata.emplace_back("telenano:non_finite_replaced", std::to_string(bad));
  return bad;
}

}  // namespace telenano::surface
