// Colour maps for height data: gray (the 2-D gray-level image of the paper's
// Sec. 4.2) and the palettes AFM software uses for topography. Each is a
// table of 256 RGB entries; entry i is the colour of the normalised height
// t = i / 255, t = (z - zmin) / (zmax - zmin). Not real-time code, but every
// function here is noexcept except palette_by_name.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

namespace telenano::viewer {

enum class Palette {
  kGray,     // black to white, linear: gray level = round(255 t)
  kGold,     // black, brown, gold, pale yellow, white (like Gwyddion's "Gold")
  kAfmhot,   // black, red, orange, yellow, white (gnuplot's afmhot ramps)
  kViridis,  // perceptually uniform purple-blue-green-yellow
};

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

inline constexpr std::size_t kPaletteSize = 256;
using PaletteTable = std::array<Rgb8, kPaletteSize>;

// The 256-entry table of a palette (built once, then shared).
const PaletteTable& palette_table(Palette p) noexcept;

// Colour of normalised height t in [0, 1] (clamped; NaN gives entry 0),
// nearest table entry: index round(255 t).
Rgb8 palette_colour(Palette p, double t) noexcept;

// Names as the command line spells them: "gray", "gold", "afmhot", "viridis".
std::string_view palette_name(Palette p) noexcept;
std::span<const Palette> all_palettes() noexcept;

// The palette of that name; throws InvalidParameter("palette") naming the
// accepted names otherwise.
Palette palette_by_name(std::string_view name);

}  // namespace telenano::viewer
