// Reader of Gwyddion's ASCII matrix export (.txt, .asc): rows of numbers
// separated by blanks, top row first, with or without Gwyddion's header of
// "# Key: value" lines ("# Channel:", "# Width: 1.000 µm", "# Height:",
// "# Value units:"). Not real-time safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "telenano/surface/height_map.hpp"

namespace telenano::surface {

// What a headerless file cannot say. NaN fields mean "from the header, or the
// default": xreal, yreal 1 m (as Gwyddion's own default), units "m".
struct AsciiOptions {
  double xreal = std::numeric_limits<double>::quiet_NaN();  // width [m], overrides the header
  double yreal = std::numeric_limits<double>::quiet_NaN();  // height [m], overrides the header
  std::string z_unit;  // value unit (parsed: "nm" scales to m); empty: header or "m"
};

// 40 when the first 4 KiB look like a numeric matrix or a Gwyddion ASCII
// header (text formats get a lower score than magic numbers), else 0.
int detect_ascii(std::span<const std::byte> head) noexcept;

// Parses an in-memory matrix. Throws FormatError naming `name` for a token
// that is not a number (with its line), rows of unequal length, or no data;
// "nan" tokens are replaced (replace_non_finite).
SurfaceFile read_ascii(std::span<const std::byte> bytes, std::string_view name, const AsciiOptions& options = {});

SurfaceFile read_ascii_file(const std::filesystem::path& path, const AsciiOptions& options = {});

}  // namespace telenano::surface
