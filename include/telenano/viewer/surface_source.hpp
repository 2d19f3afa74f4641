// The map a view shows, from a surface spec (load_surface.hpp: a file or
// synthetic:NAME), a channel and a levelling, as `telenano render` and the
// GUI's surface panel choose it. Setup-time code: reads files, throws.
#pragma once

#include <string>
#include <string_view>

#include "telenano/surface/height_map.hpp"

namespace telenano::viewer {

enum class Levelling {
  kNone,   // as stored
  kPlane,  // least-squares plane subtracted (Gwyddion's "plane level")
  kLines,  // row medians subtracted (Gwyddion's "align rows")
};

// "none", "plane", "lines"; throws InvalidParameter("--level") otherwise.
Levelling levelling_by_name(std::string_view name);
std::string_view levelling_name(Levelling l) noexcept;

// Loads `spec`, takes channel `channel` (its id in the file; -1: the first)
// and levels it. Throws FileError / FormatError naming the file,
// InvalidParameter("--channel") listing the file's channel ids, and Error
// naming the spec when the map cannot be shown (check_displayable: empty,
// constant, non-finite). Reports in
// `non_finite_replaced` how many NaN samples the reader replaced by the mean.
surface::HeightMap load_display_surface(std::string_view spec, int channel = -1, Levelling levelling = Levelling::kNone,
                                        std::size_t* non_finite_replaced = nullptr);

}  // namespace telenano::viewer
