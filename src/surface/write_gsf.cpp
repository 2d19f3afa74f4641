#include "telenano/surface/write_gsf.hpp"

#include <bit>
#include <cstring>
#include <string>

#include <fmt/format.h>

#include "telenano/surface/file_bytes.hpp"

namespace telenano::surface {
namespace {
std::string clean(std::string_view s, bool is_key) {
  std::string out(s);
  for (char& ch : out) {
    if (ch == '\n' || ch == '\r' || ch == '\0' || (is_key && ch == '=')) ch = ' ';
  }
  // Surrounding blanks would be trimmed by any reader.
  const auto b = out.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return out.substr(b, out.find_last_not_of(" \t") - b + 1);
}
}  // namespace

std::vector<std::byte> write_gsf(const HeightMap& map) {
  map.validate("gsf channel");
  std::string h = "Gwyddion Simple Field 1.0\n";
  h += fmt::format("XRes = {}\nYRes = {}\n", map.xres, map.yres);
  h += fmt::format("XReal = {:.17g}\nYReal = {:.17g}\n", map.xreal, map.yreal);
  h += fmt::format("XOffset = {:.17g}\nYOffset = {:.17g}\n", map.xoff, map.yoff);
  if (!map.title.empty()) h += fmt::format("Title = {}\n", clean(map.title, false));
  h += fmt::format("XYUnits = {}\nZUnits = {}\n", clean(map.xy_unit, false), clean(map.z_unit, false));
  for (const auto& [k, v] : map.metadata) {
    const std::string key = clean(k, true);
    if (!key.empty()) h += fmt::format("{} = {}\n", key, clean(v, false));
  }
  const std::size_t padded = (h.size() / 4 + 1) * 4;
  h.resize(padded, '\0');
  std::vector<std::byte> out(padded + map.data.size() * 4);
  std::memcpy(out.data(), h.data(), padded);
  // The samples are float32 already: GSF's data block is their bytes.
  static_assert(sizeof(Sample) == 4 && std::endian::native == std::endian::little);
  std::memcpy(out.data() + padded, map.data.data(), map.data.size() * 4);
  return out;
}

void write_gsf_file(const std::filesystem::path& path, const HeightMap& map) { write_file_bytes(path, write_gsf(map)); }

}  // namespace telenano::surface
