// Reader of grayscale PNG height maps (16-bit, also 8-bit) with a physical
// scale the user gives, since a PNG carries none: level L of a B-bit image
// becomes z = zmin + L / (2^B - 1) * (zmax - zmin). Rows are top-first, as
// in the PNG. Colour images are refused. Not real-time safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "telenano/surface/height_map.hpp"

namespace telenano::surface {

struct PngScale {
  double xreal = std::numeric_limits<double>::quiet_NaN();  // width [m], required
  double yreal = std::numeric_limits<double>::quiet_NaN();  // height [m]; NaN: square pixels
  double zmin = 0.0;                                        // height of level 0 [m]
  double zmax = std::numeric_limits<double>::quiet_NaN();   // height of the top level [m], required
};

// 100 for the PNG signature.
int detect_png(std::span<const std::byte> head) noexcept;

// Parses an in-memory PNG. Throws InvalidParameter when `scale` lacks xreal
// or zmax, FormatError naming `name` for a damaged PNG (libpng's message), a
// colour image or absurd dimensions.
SurfaceFile read_png(std::span<const std::byte> bytes, std::string_view name, const PngScale& scale);

SurfaceFile read_png_file(const std::filesystem::path& path, const PngScale& scale);

// A 16-bit grayscale PNG of `map`, its z range mapped onto 0..65535 (a flat
// map gives level 0); `zmin`, `zmax` receive the range to read it back with.
// For tests, seed corpora and export to image tools.
std::vector<std::byte> write_png16(const HeightMap& map, double& zmin, double& zmax);

// How encode_png reads its rows.
enum class PngLayout {
  kGray16,        // 16-bit gray, big-endian: 2 bytes a pixel
  kRgbFromRgba8,  // 8-bit RGBA, 4 bytes a pixel, written as RGB (the alpha byte dropped)
};

// The PNG of `height` rows of `width` pixels each (libpng's writer, shared by
// write_png16 and the viewer's stills). Returns false with libpng's message
// in `error` when libpng cannot encode them.
bool encode_png(std::uint32_t width, std::uint32_t height, PngLayout layout, std::uint8_t* const* rows,
                std::vector<std::byte>& out, std::string& error);

}  // namespace telenano::surface
