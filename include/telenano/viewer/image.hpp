// An RGBA8 image in memory (what glReadPixels gives, rows turned top-first)
// and its PNG file. Setup-time code: allocates, may throw.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "telenano/viewer/palette.hpp"

namespace telenano::viewer {

struct RgbaImage {
  int width = 0;                     // [px]
  int height = 0;                    // [px]
  std::vector<std::uint8_t> pixels;  // width * height * 4 bytes, R G B A, top row first

  // Colour at column x, row y from the top (no bounds check).
  Rgb8 at(int x, int y) const noexcept {
    const std::size_t i =
        (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
    return {pixels[i], pixels[i + 1], pixels[i + 2]};
  }
};

// Writes an 8-bit RGB PNG (alpha dropped: the frame is opaque). Throws
// FileError naming the path when it cannot be written.
void write_png(const std::filesystem::path& path, const RgbaImage& image);

// Reads any PNG (gray, palette, RGB, with or without alpha, 8 or 16 bit) as
// RGBA8, e.g. an experiment's force.png for the GUI. Throws FileError naming
// the path and libpng's reason (missing file, not a PNG, damaged data, larger
// than 16384 px a side).
RgbaImage read_png(const std::filesystem::path& path);

}  // namespace telenano::viewer
