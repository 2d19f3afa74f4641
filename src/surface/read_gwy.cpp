#include "telenano/surface/read_gwy.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "byte_cursor.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/file_bytes.hpp"
#include "telenano/surface/units.hpp"

namespace telenano::surface {
namespace {

constexpr std::string_view kGwyFormat = "gwy";
// Deeper nesting than any Gwyddion object uses; bounds the recursion on
// hostile input.
constexpr int kMaxDepth = 32;

struct Object;

// One component of a serialized object. Only what the reader uses is kept:
// scalars, strings, nested objects and double arrays (as a view into the
// file, copied once into the channel).
struct Component {
  std::string_view name;
  char type = 0;
  std::int64_t ival = 0;
  double dval = 0.0;
  std::string_view sval;
  std::unique_ptr<Object> obj;
  std::span<const std::byte> doubles;  // raw bytes of a 'D' array
};

struct Object {
  std::string_view type;
  std::vector<Component> comps;

  const Component* find(std::string_view n, char t) const {
    for (const auto& c : comps) {
      if (c.name == n && c.type == t) return &c;
    }
    return nullptr;
  }
};

std::unique_ptr<Object> parse_object(detail::ByteCursor& cur, int depth);

void skip_object(detail::ByteCursor& cur) {
  cur.read_cstring("object type name");
  const auto size = cur.read_le<std::uint32_t>("object size");
  cur.take(size, "object body");
}

void parse_component(detail::ByteCursor& cur, Component& c, int depth) {
  c.name = cur.read_cstring("component name");
  c.type = static_cast<char>(cur.read_le<std::uint8_t>("component type"));
  auto array_count = [&](std::size_t item) {
    const auto n = cur.read_le<std::uint32_t>(fmt::format("array length of '{}'", c.name));
    cur.need(static_cast<std::size_t>(n) * item, fmt::format("array '{}' of {} items", c.name, n));
    return static_cast<std::size_t>(n);
  };
  switch (c.type) {
    case 'b':
    case 'c': c.ival = cur.read_le<std::uint8_t>(c.name); break;
    case 'i': c.ival = cur.read_le<std::int32_t>(c.name); break;
    case 'q': c.ival = cur.read_le<std::int64_t>(c.name); break;
    case 'd': c.dval = cur.read_le<double>(c.name); break;
    case 's': c.sval = cur.read_cstring(c.name); break;
    case 'o': c.obj = parse_object(cur, depth + 1); break;
    case 'C': cur.take(array_count(1), c.name); break;
    case 'I': cur.take(array_count(4) * 4, c.name); break;
    case 'Q': cur.take(array_count(8) * 8, c.name); break;
    case 'D': c.doubles = cur.take(array_count(8) * 8, c.name); break;
    case 'S': {
      const std::size_t n = array_count(1);  // each string takes at least its NUL
      for (std::size_t i = 0; i < n; ++i) cur.read_cstring(c.name);
      break;
    }
    case 'O': {
      const std::size_t n = array_count(5);  // each object takes at least a NUL and a size
      for (std::size_t i = 0; i < n; ++i) skip_object(cur);
      break;
    }
    default:
      cur.fail(fmt::format("component '{}' has unknown type byte 0x{:02x}", sanitize_text(c.name),
                           static_cast<unsigned char>(c.type)));
  }
}

std::unique_ptr<Object> parse_object(detail::ByteCursor& cur, int depth) {
  if (depth > kMaxDepth) cur.fail(fmt::format("objects nested deeper than {}", kMaxDepth));
  auto obj = std::make_unique<Object>();
  obj->type = cur.read_cstring("object type name");
  const auto size = cur.read_le<std::uint32_t>("object size");
  const std::size_t start = cur.offset();
  cur.need(size, fmt::format("body of object {}", sanitize_text(obj->type)));
  // Components are parsed from a cursor limited to the object's body, so a
  // wrong component can never run into the next object.
  detail::ByteCursor body = cur.limited(start + size);
  while (body.remaining() > 0) {
    Component c;
    parse_component(body, c, depth);
    obj->comps.push_back(std::move(c));
  }
  cur.take(size, "object body");
  return obj;
}

std::optional<int> channel_id(std::string_view key, std::string_view suffix) {
  if (key.size() < 2 + suffix.size() || key.front() != '/') return std::nullopt;
  if (key.substr(key.size() - suffix.size()) != suffix) return std::nullopt;
  const auto digits = key.substr(1, key.size() - 1 - suffix.size());
  if (digits.empty() || digits.size() > 9) return std::nullopt;
  int id = 0;
  const auto* end = digits.data() + digits.size();
  const auto r = std::from_chars(digits.data(), end, id);
  if (r.ec != std::errc() || r.ptr != end || digits.front() == '-' || digits.front() == '+') return std::nullopt;
  return id;
}

ParsedUnit field_unit(const Object& field, std::string_view comp) {
  const Component* u = field.find(comp, 'o');
  if (u == nullptr || u->obj == nullptr) return {"", 1.0, true};
  const Component* s = u->obj->find("unitstr", 's');
  return parse_unit(s != nullptr ? s->sval : std::string_view{});
}

HeightMap make_channel(const Object& field, int id, std::string_view name) {
  auto bad = [&](std::string_view what) {
    throw FormatError(name, kGwyFormat, fmt::format("channel {}: {}", id, what));
  };
  const Component* xres = field.find("xres", 'i');
  const Component* yres = field.find("yres", 'i');
  const Component* data = field.find("data", 'D');
  if (xres == nullptr || yres == nullptr) bad("GwyDataField has no xres/yres");
  if (data == nullptr) bad("GwyDataField has no data array");
  if (xres->ival < 1 || yres->ival < 1) bad(fmt::format("xres = {}, yres = {}: must be >= 1", xres->ival, yres->ival));
  const auto nx = static_cast<std::size_t>(xres->ival);
  const auto ny = static_cast<std::size_t>(yres->ival);
  if (nx > kMaxPixels || ny > kMaxPixels / nx) bad(fmt::format("xres*yres = {} x {} is absurd", nx, ny));
  if (data->doubles.size() != nx * ny * 8) {
    bad(fmt::format("data has {} values, xres*yres = {}", data->doubles.size() / 8, nx * ny));
  }
  HeightMap m;
  m.id = id;
  m.xres = nx;
  m.yres = ny;
  auto real = [&](std::string_view key, double fallback) {
    const Component* c = field.find(key, 'd');
    return c != nullptr ? c->dval : fallback;
  };
  const ParsedUnit uxy = field_unit(field, "si_unit_xy");
  const ParsedUnit uz = field_unit(field, "si_unit_z");
  m.xy_unit = uxy.base;
  m.z_unit = uz.base;
  m.xreal = real("xreal", 1.0) * uxy.factor;
  m.yreal = real("yreal", 1.0) * uxy.factor;
  m.xoff = real("xoff", 0.0) * uxy.factor;
  m.yoff = real("yoff", 0.0) * uxy.factor;
  if (!(std::isfinite(m.xreal) && m.xreal > 0.0)) bad(fmt::format("xreal = {}: must be finite and > 0", m.xreal));
  if (!(std::isfinite(m.yreal) && m.yreal > 0.0)) bad(fmt::format("yreal = {}: must be finite and > 0", m.yreal));
  if (!std::isfinite(m.xoff) || !std::isfinite(m.yoff)) bad("offsets must be finite");
  m.data.resize(nx * ny);
  if constexpr (std::endian::native == std::endian::big) {
    static_assert(std::endian::native == std::endian::little, "big-endian hosts: byte-swap here");
  }
  // Gwyddion's doubles, scaled to the base unit and rounded once to float
  // (a value beyond float's range becomes inf, and the caller's
  // replace_non_finite takes it like a NaN in the file).
  const std::byte* src = data->doubles.data();
  Sample* dst = m.data.data();
  for (std::size_t i = 0; i < nx * ny; ++i) {
    double v;
    std::memcpy(&v, src + 8 * i, 8);
    dst[i] = static_cast<Sample>(v * uz.factor);
  }
  return m;
}

}  // namespace

int detect_gwy(std::span<const std::byte> head) noexcept {
  const auto s = detail::as_chars(head);
  if (s.starts_with("GWYP")) return 100;
  if (s.starts_with("GWYO")) return 60;  // Gwyddion 1.x: recognised, refused with a message
  return 0;
}

SurfaceFile read_gwy(std::span<const std::byte> bytes, std::string_view name) {
  detail::ByteCursor cur(bytes, name, kGwyFormat);
  const auto magic = detail::as_chars(cur.take(4, "magic"));
  if (magic == "GWYO") cur.fail("GWYO files of Gwyddion 1.x are not supported (re-save in Gwyddion 2)");
  if (magic != "GWYP") cur.fail("not a Gwyddion file: no GWYP magic");
  const std::unique_ptr<Object> top = parse_object(cur, 0);
  if (top->type != "GwyContainer") {
    throw FormatError(name, kGwyFormat, fmt::format("top object is '{}', not GwyContainer", sanitize_text(top->type)));
  }
  SurfaceFile out;
  out.format = std::string(kGwyFormat);
  for (const auto& c : top->comps) {
    if (c.type != 'o' || c.obj == nullptr || c.obj->type != "GwyDataField") continue;
    const auto id = channel_id(c.name, "/data");
    if (!id) continue;  // masks (/0/mask), presentations (/0/show) and others
    HeightMap m = make_channel(*c.obj, *id, name);
    if (const Component* t = top->find(fmt::format("/{}/data/title", *id), 's')) m.title = std::string(t->sval);
    if (const Component* meta = top->find(fmt::format("/{}/meta", *id), 'o'); meta != nullptr && meta->obj) {
      for (const auto& mc : meta->obj->comps) {
        if (mc.type == 's') m.metadata.emplace_back(std::string(mc.name), std::string(mc.sval));
      }
    }
    replace_non_finite(m, name, kGwyFormat);
    out.channels.push_back(std::move(m));
  }
  if (out.channels.empty()) throw FormatError(name, kGwyFormat, "no data field (image channel) in the file");
  std::stable_sort(out.channels.begin(), out.channels.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return out;
}

SurfaceFile read_gwy_file(const std::filesystem::path& path) {
  MappedFile f(path);
  return read_gwy(f.bytes(), f.path());
}

}  // namespace telenano::surface
