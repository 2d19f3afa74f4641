// Format detection by content, in Gwyddion's manner: every reader scores the
// first bytes (0 = surely not, 100 = its magic number) and the best score
// wins; the file name's extension only breaks ties and names text formats
// that carry no magic. Real-time safe (no allocation, noexcept).
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

namespace telenano::surface {

enum class Format { kUnknown, kGwy, kGsf, kNanoscope, kSxm, kAscii, kPng };

struct Detection {
  Format format = Format::kUnknown;
  int score = 0;  // 0..100 (+10 when the extension agrees)
};

// Best guess for a file whose first bytes (ideally >= 4 KiB) are `head` and
// whose name is `file_name` (used for the extension only).
Detection detect_format(std::span<const std::byte> head, std::string_view file_name) noexcept;

// "gwy", "gsf", "nanoscope", "sxm", "ascii", "png" or "unknown".
std::string_view format_name(Format f) noexcept;

}  // namespace telenano::surface
