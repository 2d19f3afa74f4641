#include "telenano/surface/read_ascii.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "byte_cursor.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/file_bytes.hpp"
#include "telenano/surface/units.hpp"
#include "text_header.hpp"

namespace telenano::surface {
namespace {
constexpr std::string_view kAsciiFormat = "ascii";

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; }
}  // namespace

int detect_ascii(std::span<const std::byte> head) noexcept {
  const auto s = detail::as_chars(head.first(std::min<std::size_t>(head.size(), 4096)));
  if (s.empty()) return 0;
  if (s.starts_with("# Channel:")) return 60;
  std::size_t digits = 0;
  bool comment = false;
  for (char c : s) {
    if (comment) {
      comment = c != '\n';
      continue;
    }
    if (c == '#') {
      comment = true;
    } else if (c >= '0' && c <= '9') {
      ++digits;
    } else if (!(is_blank(c) || c == '\n' || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E' || c == 'n' ||
                 c == 'a' || c == 'N' || c == 'A')) {
      return 0;
    }
  }
  return digits > 0 ? 40 : 0;
}

SurfaceFile read_ascii(std::span<const std::byte> bytes, std::string_view name, const AsciiOptions& options) {
  const std::string_view text = detail::as_chars(bytes);
  auto fail = [&](std::string_view why) -> void { throw FormatError(name, kAsciiFormat, why); };
  HeightMap m;
  m.title = "ASCII matrix";
  double xreal = 1.0, yreal = 1.0;
  std::string z_unit_text = "m";
  std::size_t cols = 0, rows = 0, line_no = 0, pos = 0;
  m.data.reserve(std::min<std::size_t>(text.size() / 2, kMaxPixels));
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (line.starts_with('#')) {
      const auto colon = line.find(':');
      if (colon == std::string_view::npos) continue;
      const auto key = detail::trim(line.substr(1, colon - 1));
      const auto value = detail::trim(line.substr(colon + 1));
      auto length = [&]() {
        const auto parts = detail::split_ws(value);
        double v = std::numeric_limits<double>::quiet_NaN();
        if (!parts.empty()) v = detail::parse_double(parts[0]).value_or(v);
        const ParsedUnit u = parse_unit(parts.size() > 1 ? parts[1] : std::string_view("m"));
        if (!(v > 0) || !std::isfinite(v) || u.base != "m") {
          fail(fmt::format("line {}: {} = '{}': not a length", line_no, key, sanitize_text(value)));
        }
        return v * u.factor;
      };
      if (key == "Channel") {
        m.title = std::string(value);
      } else if (key == "Width") {
        xreal = length();
      } else if (key == "Height") {
        yreal = length();
      } else if (key == "Value units") {
        z_unit_text = std::string(value);
      } else {
        m.metadata.emplace_back(std::string(key), std::string(value));
      }
      continue;
    }
    std::size_t count = 0;
    std::size_t i = 0;
    while (true) {
      while (i < line.size() && is_blank(line[i])) ++i;
      if (i >= line.size()) break;
      double v = 0.0;
      const char* b = line.data() + i;
      const char* e = line.data() + line.size();
      if (*b == '+') ++b;
      const auto r = std::from_chars(b, e, v);
      if (r.ec == std::errc::result_out_of_range) {
        v = std::numeric_limits<double>::quiet_NaN();  // replaced below like a NaN
      } else if (r.ec != std::errc() || (r.ptr < e && !is_blank(*r.ptr))) {
        std::size_t j = i;
        while (j < line.size() && !is_blank(line[j])) ++j;
        fail(fmt::format("line {}: '{}' is not a number", line_no,
                         sanitize_text(line.substr(i, std::min<std::size_t>(j - i, 40)))));
      }
      const char* stop = r.ptr;
      while (stop < e && !is_blank(*stop)) ++stop;
      i = static_cast<std::size_t>(stop - line.data());
      if (m.data.size() >= kMaxPixels) fail("more than 2^28 values");
      m.data.push_back(static_cast<Sample>(v));
      ++count;
    }
    if (count == 0) continue;
    if (cols == 0) cols = count;
    if (count != cols) fail(fmt::format("line {} has {} values, the first row has {}", line_no, count, cols));
    ++rows;
  }
  if (rows == 0) fail("no numbers in the file");
  m.xres = cols;
  m.yres = rows;
  m.xreal = std::isnan(options.xreal) ? xreal : options.xreal;
  m.yreal = std::isnan(options.yreal) ? yreal : options.yreal;
  if (!(std::isfinite(m.xreal) && m.xreal > 0)) throw InvalidParameter("xreal", m.xreal, "must be finite and > 0");
  if (!(std::isfinite(m.yreal) && m.yreal > 0)) throw InvalidParameter("yreal", m.yreal, "must be finite and > 0");
  const ParsedUnit uz =
      parse_unit(options.z_unit.empty() ? std::string_view(z_unit_text) : std::string_view(options.z_unit));
  m.z_unit = uz.base;
  if (uz.factor != 1.0) {
    for (Sample& v : m.data) v = static_cast<Sample>(v * uz.factor);
  }
  replace_non_finite(m, name, kAsciiFormat);
  return SurfaceFile::of_one(kAsciiFormat, std::move(m));
}

SurfaceFile read_ascii_file(const std::filesystem::path& path, const AsciiOptions& options) {
  MappedFile f(path);
  return read_ascii(f.bytes(), f.path(), options);
}

}  // namespace telenano::surface
