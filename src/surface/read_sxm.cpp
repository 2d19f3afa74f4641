#include "telenano/surface/read_sxm.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "byte_cursor.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/file_bytes.hpp"
#include "telenano/surface/units.hpp"
#include "text_header.hpp"

namespace telenano::surface {
namespace {

constexpr std::string_view kSxmFormat = "sxm";

struct SxmEntry {
  std::string_view key;
  std::string_view value;  // every line up to the next ":KEY:" line
};

std::vector<SxmEntry> parse_sxm_header(std::string_view header) {
  std::vector<SxmEntry> out;
  std::size_t value_start = 0;
  std::size_t pos = 0;
  while (pos < header.size()) {
    const std::size_t eol = std::min(header.find('\n', pos), header.size());
    std::string_view line = header.substr(pos, eol - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.size() >= 2 && line.front() == ':' && line.back() == ':') {
      if (!out.empty()) out.back().value = header.substr(value_start, pos - value_start);
      out.push_back({line.substr(1, line.size() - 2), {}});
      value_start = eol + 1 <= header.size() ? eol + 1 : header.size();
    }
    pos = eol + 1;
  }
  if (!out.empty() && value_start <= header.size()) out.back().value = header.substr(value_start);
  return out;
}

}  // namespace

int detect_sxm(std::span<const std::byte> head) noexcept {
  const auto s = detail::as_chars(head);
  if (s.starts_with(":NANONIS_VERSION:")) return 100;
  if (s.starts_with(":SCANIT_TYPE:")) return 90;
  return 0;
}

SurfaceFile read_sxm(std::span<const std::byte> bytes, std::string_view name) {
  const std::string_view text = detail::as_chars(bytes);
  auto fail = [&](std::string_view why) -> void { throw FormatError(name, kSxmFormat, why); };
  if (detect_sxm(bytes) == 0) fail("no ':NANONIS_VERSION:' header");
  const std::size_t end = text.find(":SCANIT_END:");
  if (end == std::string_view::npos) fail("header has no ':SCANIT_END:' (truncated?)");
  const std::size_t marker = text.find("\x1a\x04", end);
  if (marker == std::string_view::npos) fail("no 0x1A 0x04 data marker after ':SCANIT_END:' (truncated?)");
  const std::size_t data_start = marker + 2;
  const auto entries = parse_sxm_header(text.substr(0, end));
  auto find = [&](std::string_view key) -> std::optional<std::string_view> {
    for (const auto& e : entries) {
      if (e.key == key) return e.value;
    }
    return std::nullopt;
  };
  auto require = [&](std::string_view key) {
    auto v = find(key);
    if (!v) fail(fmt::format("header lacks :{}:", key));
    return detail::trim(*v);
  };

  const auto type = detail::split_ws(require("SCANIT_TYPE"));
  if (type.size() != 2 || type[0] != "FLOAT" || (type[1] != "MSBFIRST" && type[1] != "LSBFIRST")) {
    fail(fmt::format("SCANIT_TYPE = '{}': only FLOAT MSBFIRST/LSBFIRST is supported",
                     sanitize_text(require("SCANIT_TYPE"))));
  }
  const bool big_endian = type[1] == "MSBFIRST";

  const std::string_view pixels_text = require("SCAN_PIXELS");
  const auto pixels = detail::split_ws(pixels_text);
  std::optional<std::size_t> nx, ny;
  if (pixels.size() == 2) {
    nx = detail::parse_size(pixels[0], kMaxPixels);
    ny = detail::parse_size(pixels[1], kMaxPixels);
  }
  if (!nx || !ny || *nx == 0 || *ny == 0 || *nx > kMaxPixels / *ny) {
    fail(fmt::format("SCAN_PIXELS = '{}': need two sizes with a product in [1, 2^28]", sanitize_text(pixels_text)));
  }
  auto pair_of = [&](std::string_view key, bool positive) {
    const std::string_view v = require(key);
    const auto parts = detail::split_ws(v);
    std::optional<double> a, b;
    if (parts.size() == 2) {
      a = detail::parse_double(parts[0]);
      b = detail::parse_double(parts[1]);
    }
    if (!a || !b || !std::isfinite(*a) || !std::isfinite(*b) || (positive && (*a <= 0 || *b <= 0))) {
      fail(fmt::format("{} = '{}': need two finite numbers{}", key, sanitize_text(v), positive ? " > 0" : ""));
    }
    return std::pair{*a, *b};
  };
  const auto [xreal, yreal] = pair_of("SCAN_RANGE", true);
  std::pair<double, double> centre{0.0, 0.0};
  if (find("SCAN_OFFSET")) centre = pair_of("SCAN_OFFSET", false);
  const std::string_view dir = find("SCAN_DIR") ? require("SCAN_DIR") : std::string_view("down");
  if (dir != "up" && dir != "down") fail(fmt::format("SCAN_DIR = '{}': must be up or down", sanitize_text(dir)));

  // DATA_INFO: a header row naming the columns, then one row per channel.
  struct Frame {
    std::string title;
    std::string unit;
    bool backward;
  };
  std::vector<Frame> frames;
  {
    std::string_view table = require("DATA_INFO");
    std::vector<std::string_view> rows;
    while (!table.empty()) {
      const std::size_t eol = table.find('\n');
      const std::string_view row = detail::trim(table.substr(0, eol));
      table = eol == std::string_view::npos ? std::string_view{} : table.substr(eol + 1);
      if (!row.empty()) rows.push_back(row);
    }
    if (rows.empty()) fail("DATA_INFO table is empty");
    const auto head = detail::split_ws(rows[0]);
    std::size_t col_name = head.size(), col_unit = head.size(), col_dir = head.size();
    for (std::size_t i = 0; i < head.size(); ++i) {
      if (head[i] == "Name") col_name = i;
      if (head[i] == "Unit") col_unit = i;
      if (head[i] == "Direction") col_dir = i;
    }
    if (col_name == head.size() || col_dir == head.size()) fail("DATA_INFO has no Name or Direction column");
    for (std::size_t r = 1; r < rows.size(); ++r) {
      // Columns are tab-separated; names may contain spaces.
      std::vector<std::string_view> cells;
      std::string_view row = rows[r];
      while (true) {
        const std::size_t t = row.find('\t');
        cells.push_back(detail::trim(row.substr(0, t)));
        if (t == std::string_view::npos) break;
        row = row.substr(t + 1);
      }
      if (cells.size() < head.size()) cells = detail::split_ws(rows[r]);
      if (cells.size() <= std::max(col_name, col_dir)) fail(fmt::format("DATA_INFO row {} has too few columns", r));
      const std::string title(cells[col_name]);
      const std::string unit = col_unit < cells.size() ? std::string(cells[col_unit]) : std::string();
      const std::string_view d = cells[col_dir];
      if (d == "both") {
        frames.push_back({title + " (Forward)", unit, false});
        frames.push_back({title + " (Backward)", unit, true});
      } else if (d == "forward") {
        frames.push_back({title + " (Forward)", unit, false});
      } else if (d == "backward") {
        frames.push_back({title + " (Backward)", unit, true});
      } else {
        fail(fmt::format("DATA_INFO row {}: Direction = '{}': must be both, forward or backward", r, sanitize_text(d)));
      }
    }
  }
  if (frames.empty()) fail("DATA_INFO lists no channel");
  const std::size_t n = *nx * *ny;
  const std::size_t have = bytes.size() - data_start;
  if (frames.size() > have / (n * 4)) {
    fail(fmt::format("{} frames of {} x {} float32 need {} bytes of data, the file has {} (truncated?)", frames.size(),
                     *nx, *ny, frames.size() * n * 4, have));
  }

  SurfaceFile out;
  out.format = std::string(kSxmFormat);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    HeightMap m;
    m.id = static_cast<int>(f);
    m.title = frames[f].title;
    m.xres = *nx;
    m.yres = *ny;
    m.xreal = xreal;
    m.yreal = yreal;
    // Nanonis gives the centre of the frame; Gwyddion's offset is its corner.
    m.xoff = centre.first - xreal / 2;
    m.yoff = centre.second - yreal / 2;
    const ParsedUnit u = parse_unit(frames[f].unit);
    m.z_unit = u.base;
    for (const auto& e : entries) {
      if (e.key != "DATA_INFO" && e.key != "Z-CONTROLLER")
        m.metadata.emplace_back(std::string(e.key), std::string(detail::trim(e.value)));
    }
    m.data.resize(n);
    const std::byte* src = bytes.data() + data_start + f * n * 4;
    for (std::size_t i = 0; i < *ny; ++i) {
      // Stored row i is the top row for SCAN_DIR down, the bottom one for up.
      const std::size_t r = dir == "down" ? i : *ny - 1 - i;
      Sample* dst = m.data.data() + r * *nx;
      for (std::size_t c = 0; c < *nx; ++c) {
        std::uint32_t bits;
        std::memcpy(&bits, src + 4 * (i * *nx + c), 4);
        if (big_endian) bits = __builtin_bswap32(bits);
        float v;
        std::memcpy(&v, &bits, 4);
        dst[frames[f].backward ? *nx - 1 - c : c] = static_cast<Sample>(static_cast<double>(v) * u.factor);
      }
    }
    replace_non_finite(m, name, kSxmFormat);
    out.channels.push_back(std::move(m));
  }
  return out;
}

SurfaceFile read_sxm_file(const std::filesystem::path& path) {
  MappedFile f(path);
  return read_sxm(f.bytes(), f.path());
}

}  // namespace telenano::surface
