#include "telenano/viewer/palette.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "telenano/core/error.hpp"

namespace telenano::viewer {
namespace {

// A colour stop at normalised height t (components in [0, 1]).
struct Stop {
  double t, r, g, b;
};

template <std::size_t N>
PaletteTable from_stops(const std::array<Stop, N>& stops) {
  PaletteTable table{};
  for (std::size_t i = 0; i < kPaletteSize; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(kPaletteSize - 1);
    std::size_t k = 1;
    while (k + 1 < N && stops[k].t < t) ++k;
    const Stop& a = stops[k - 1];
    const Stop& b = stops[k];
    const double s = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
    auto channel = [&](double x, double y) {
      return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(x + s * (y - x), 0.0, 1.0)));
    };
    table[i] = {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
  }
  return table;
}

PaletteTable make_gray() {
  PaletteTable table{};
  for (std::size_t i = 0; i < kPaletteSize; ++i) {
    const auto v = static_cast<std::uint8_t>(i);
    table[i] = {v, v, v};
  }
  return table;
}

// Dark brown through gold to white: heights read as a lit metal surface, the
// look AFM users know from Gwyddion's default colour scan views.
PaletteTable make_gold() {
  // Starts just above black so that shading still shows on the lowest areas.
  return from_stops(std::array<Stop, 5>{{{0.0, 0.10, 0.05, 0.0},
                                         {0.30, 0.38, 0.17, 0.02},
                                         {0.65, 0.86, 0.58, 0.12},
                                         {0.88, 1.0, 0.92, 0.55},
                                         {1.0, 1.0, 1.0, 1.0}}});
}

// r, g, b ramps of slope 2 offset by 0.5 (the gnuplot/matplotlib "afmhot").
PaletteTable make_afmhot() {
  PaletteTable table{};
  for (std::size_t i = 0; i < kPaletteSize; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(kPaletteSize - 1);
    auto ramp = [](double x) { return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(x, 0.0, 1.0))); };
    table[i] = {ramp(2.0 * t), ramp(2.0 * t - 0.5), ramp(2.0 * t - 1.0)};
  }
  return table;
}

// The ten published key colours of viridis at t = 0, 1/9, ..., 1
// (#440154 ... #fde725), linearly interpolated.
PaletteTable make_viridis() {
  constexpr std::array<std::uint32_t, 10> hex{0x440154, 0x482878, 0x3e4989, 0x31688e, 0x26828e,
                                              0x1f9e89, 0x35b779, 0x6ece58, 0xb5de2b, 0xfde725};
  std::array<Stop, 10> stops{};
  for (std::size_t i = 0; i < hex.size(); ++i) {
    stops[i] = {static_cast<double>(i) / 9.0, static_cast<double>((hex[i] >> 16) & 0xff) / 255.0,
                static_cast<double>((hex[i] >> 8) & 0xff) / 255.0, static_cast<double>(hex[i] & 0xff) / 255.0};
  }
  return from_stops(stops);
}

constexpr std::array<Palette, 4> kAll{Palette::kGray, Palette::kGold, Palette::kAfmhot, Palette::kViridis};

}  // namespace

const PaletteTable& palette_table(Palette p) noexcept {
  static const PaletteTable gray = make_gray();
  static const PaletteTable gold = make_gold();
  static const PaletteTable afmhot = make_afmhot();
  static const PaletteTable viridis = make_viridis();
  switch (p) {
    case Palette::kGold: return gold;
    case Palette::kAfmhot: return afmhot;
    case Palette::kViridis: return viridis;
    case Palette::kGray: break;
  }
  return gray;
}

Rgb8 palette_colour(Palette p, double t) noexcept {
  if (!(t >= 0.0)) t = 0.0;  // also catches NaN
  if (t > 1.0) t = 1.0;
  const auto i = static_cast<std::size_t>(std::lround(t * static_cast<double>(kPaletteSize - 1)));
  return palette_table(p)[i];
}

std::string_view palette_name(Palette p) noexcept {
  switch (p) {
    case Palette::kGold: return "gold";
    case Palette::kAfmhot: return "afmhot";
    case Palette::kViridis: return "viridis";
    case Palette::kGray: break;
  }
  return "gray";
}

std::span<const Palette> all_palettes() noexcept { return kAll; }

Palette palette_by_name(std::string_view name) {
  for (Palette p : kAll)
    if (palette_name(p) == name) return p;
  if (name == "grey") return Palette::kGray;
  throw InvalidParameter("palette", name, "must be one of gray, gold, afmhot, viridis");
}

}  // namespace telenano::viewer
