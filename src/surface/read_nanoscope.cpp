#include "telenano/surface/read_nanoscope.hpp"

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

constexpr std::string_view kNanoscopeFormat = "nanoscope";

struct Section {
  std::string_view name;
  std::vector<std::pair<std::string_view, std::string_view>> entries;

  std::optional<std::string_view> get(std::string_view key) const {
    for (const auto& [k, v] : entries) {
      if (k == key) return v;
    }
    return std::nullopt;
  }
};

std::vector<Section> parse_nanoscope_header(std::string_view header) {
  std::vector<Section> sections;
  while (!header.empty()) {
    const std::size_t eol = header.find('\n');
    std::string_view line = header.substr(0, eol);
    header = eol == std::string_view::npos ? std::string_view{} : header.substr(eol + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.size() < 2 || (line[0] != '\\' && line[0] != '?')) continue;
    line.remove_prefix(1);
    if (line[0] == '*') {
      sections.push_back({line.substr(1), {}});
      continue;
    }
    if (sections.empty()) continue;
    // Keys contain ':' ("@2:Z scale"), so the separator is the first ": "
    // or a ':' that ends the line.
    std::size_t sep = line.find(": ");
    std::string_view key, value;
    if (sep != std::string_view::npos) {
      key = line.substr(0, sep);
      value = line.substr(sep + 2);
    } else if (line.back() == ':') {
      key = line.substr(0, line.size() - 1);
    } else {
      continue;
    }
    sections.back().entries.emplace_back(detail::trim(key), detail::trim(value));
  }
  return sections;
}

// A value such as "V [Sens. Zscan] (0.006713765 V/LSB) 2.416955 V".
struct ScaledValue {
  std::string_view soft_name;  // "Sens. Zscan", empty when none
  double hard_value = 0.0;     // 2.416955
  std::string_view hard_unit;  // "V"
};

std::optional<ScaledValue> parse_scaled(std::string_view v) {
  ScaledValue out;
  // Type letter (V, C, S) first.
  const auto sp = v.find(' ');
  if (sp == std::string_view::npos) return std::nullopt;
  v = detail::trim(v.substr(sp + 1));
  if (v.starts_with('[')) {
    const auto e = v.find(']');
    if (e == std::string_view::npos) return std::nullopt;
    out.soft_name = v.substr(1, e - 1);
    v = detail::trim(v.substr(e + 1));
  }
  if (v.starts_with('(')) {
    const auto e = v.find(')');
    if (e == std::string_view::npos) return std::nullopt;
    v = detail::trim(v.substr(e + 1));
  }
  const auto parts = detail::split_ws(v);
  if (parts.empty()) return std::nullopt;
  const auto num = detail::parse_double(parts[0]);
  if (!num) return std::nullopt;
  out.hard_value = *num;
  if (parts.size() > 1) out.hard_unit = parts[1];
  return out;
}

std::optional<std::string_view> find_anywhere(const std::vector<Section>& sections, std::string_view key) {
  for (const auto& s : sections) {
    if (auto v = s.get(key)) return v;
  }
  return std::nullopt;
}

}  // namespace

int detect_nanoscope(std::span<const std::byte> head) noexcept {
  const auto s = detail::as_chars(head);
  if (s.starts_with("\\*File list") || s.starts_with("?*File list")) return 100;
  if (s.starts_with("\\*EC File list") || s.starts_with("\\*Force file list")) return 80;
  return 0;
}

SurfaceFile read_nanoscope(std::span<const std::byte> bytes, std::string_view name) {
  const std::string_view text = detail::as_chars(bytes);
  auto fail = [&](std::string_view why) -> void { throw FormatError(name, kNanoscopeFormat, why); };
  if (detect_nanoscope(bytes) == 0) fail("no '\\*File list' header");
  std::size_t end = text.find("\\*File list end");
  if (end == std::string_view::npos) end = text.find("?*File list end");
  if (end == std::string_view::npos) fail("header has no '\\*File list end' line (truncated header?)");
  const std::vector<Section> sections = parse_nanoscope_header(text.substr(0, end));

  SurfaceFile out;
  out.format = std::string(kNanoscopeFormat);
  int next_id = 0;
  for (const auto& sec : sections) {
    if (sec.name != "Ciao image list") continue;
    const int id = next_id++;
    auto get = [&](std::string_view key) {
      const auto v = sec.get(key);
      if (!v) fail(fmt::format("image {}: no '\\{}' line", id, key));
      return *v;
    };
    auto size_of = [&](std::string_view key, std::size_t limit) {
      const std::string_view v = get(key);
      const auto n = detail::parse_size(v, limit);
      if (!n) fail(fmt::format("image {}: {} = '{}': not an integer in [0, {}]", id, key, sanitize_text(v), limit));
      return *n;
    };
    HeightMap m;
    m.id = id;
    m.xres = size_of("Samps/line", kMaxPixels);
    m.yres = size_of("Number of lines", kMaxPixels);
    if (m.xres == 0 || m.yres == 0 || m.xres > kMaxPixels / m.yres) {
      fail(fmt::format("image {}: {} x {} pixels is absurd", id, m.xres, m.yres));
    }
    const std::size_t bpp = sec.get("Bytes/pixel") ? size_of("Bytes/pixel", 8) : 2;
    if (bpp != 2 && bpp != 4) fail(fmt::format("image {}: Bytes/pixel = {}: only 2 and 4 are supported", id, bpp));
    const std::size_t offset = size_of("Data offset", std::size_t{1} << 40);
    const std::size_t need = m.xres * m.yres * bpp;
    if (offset > bytes.size() || need > bytes.size() - offset) {
      fail(fmt::format("image {}: data need bytes {}..{} but the file has {} bytes (data cut off?)", id, offset,
                       offset + need, bytes.size()));
    }

    // Title: the quoted name of "\@2:Image Data: S [Height] "Height"".
    std::string_view title;
    for (const auto& [k, v] : sec.entries) {
      if (k.size() > 11 && k.starts_with('@') && k.ends_with(":Image Data")) {
        title = v;
        const auto q = v.find('"');
        const auto q2 = q == std::string_view::npos ? q : v.find('"', q + 1);
        if (q2 != std::string_view::npos) {
          title = v.substr(q + 1, q2 - q - 1);
        } else if (auto b = v.find('['); b != std::string_view::npos && v.find(']', b) != std::string_view::npos) {
          title = v.substr(b + 1, v.find(']', b) - b - 1);
        }
      }
    }
    m.title = std::string(title.empty() ? std::string_view("Image") : title);

    // Lateral size: "Scan size: 1 1 ~m" (two values) or "Scan size: 1000 nm".
    std::optional<std::string_view> scan = sec.get("Scan size");
    if (!scan) scan = find_anywhere(sections, "Scan size");
    if (!scan) fail(fmt::format("image {}: no 'Scan size'", id));
    {
      const auto parts = detail::split_ws(*scan);
      std::vector<double> nums;
      std::string_view unit;
      for (auto p : parts) {
        if (auto d = detail::parse_double(p)) {
          nums.push_back(*d);
        } else {
          unit = p;
          break;
        }
      }
      const ParsedUnit u = parse_unit(unit);
      if (nums.empty() || u.base != "m")
        fail(fmt::format("image {}: Scan size = '{}': not a length", id, sanitize_text(*scan)));
      m.xreal = nums[0] * u.factor;
      // One value: square pixels (fewer lines make a shorter slow axis).
      m.yreal =
          nums.size() > 1 ? nums[1] * u.factor : m.xreal * static_cast<double>(m.yres) / static_cast<double>(m.xres);
      if (!(std::isfinite(m.xreal) && m.xreal > 0 && std::isfinite(m.yreal) && m.yreal > 0)) {
        fail(fmt::format("image {}: Scan size = '{}': must be > 0", id, sanitize_text(*scan)));
      }
    }

    // Z scale: hard value [per full int range] times the soft scale.
    std::optional<ScaledValue> zs;
    for (const auto& [k, v] : sec.entries) {
      if (k.starts_with('@') && k.ends_with(":Z scale")) zs = parse_scaled(v);
    }
    if (!zs) fail(fmt::format("image {} ('{}'): no usable '\\@2:Z scale' line", id, sanitize_text(m.title)));
    double scale = zs->hard_value / std::pow(2.0, 8.0 * static_cast<double>(bpp));
    ParsedUnit zunit = parse_unit(zs->hard_unit);
    if (!zs->soft_name.empty()) {
      const auto soft = find_anywhere(sections, fmt::format("@{}", zs->soft_name));
      if (!soft) fail(fmt::format("image {}: soft scale '\\@{}' not in the header", id, sanitize_text(zs->soft_name)));
      const auto sv = parse_scaled(*soft);
      if (!sv)
        fail(fmt::format("image {}: soft scale '{}' = '{}' unreadable", id, sanitize_text(zs->soft_name),
                         sanitize_text(*soft)));
      scale *= sv->hard_value;
      // "nm/V": the numerator is the physical unit; no unit keeps the hard one.
      const auto slash = sv->hard_unit.find('/');
      if (slash != std::string_view::npos && slash > 0) zunit = parse_unit(sv->hard_unit.substr(0, slash));
    }
    scale *= zunit.factor;
    if (!std::isfinite(scale)) fail(fmt::format("image {}: Z scale is not finite", id));
    m.z_unit = zunit.base;

    for (const auto& [k, v] : sec.entries) m.metadata.emplace_back(std::string(k), std::string(v));

    m.data.resize(m.xres * m.yres);
    const std::byte* src = bytes.data() + offset;
    // Rows are stored bottom-up: file row i is displayed row yres-1-i.
    for (std::size_t i = 0; i < m.yres; ++i) {
      Sample* dst = m.data.data() + (m.yres - 1 - i) * m.xres;
      const std::byte* row = src + i * m.xres * bpp;
      if (bpp == 2) {
        for (std::size_t c = 0; c < m.xres; ++c) {
          std::int16_t v;
          std::memcpy(&v, row + 2 * c, 2);
          dst[c] = static_cast<Sample>(static_cast<double>(v) * scale);
        }
      } else {
        for (std::size_t c = 0; c < m.xres; ++c) {
          std::int32_t v;
          std::memcpy(&v, row + 4 * c, 4);
          dst[c] = static_cast<Sample>(static_cast<double>(v) * scale);
        }
      }
    }
    out.channels.push_back(std::move(m));
  }
  if (out.channels.empty()) fail("no '\\*Ciao image list' section (not an image file)");
  return out;
}

SurfaceFile read_nanoscope_file(const std::filesystem::path& path) {
  MappedFile f(path);
  return read_nanoscope(f.bytes(), f.path());
}

}  // namespace telenano::surface
