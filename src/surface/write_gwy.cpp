#include "telenano/surface/write_gwy.hpp"

#include <cstring>
#include <set>
#include <span>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/surface/file_bytes.hpp"

namespace telenano::surface {
namespace {

class Serializer {
 public:
  explicit Serializer(std::vector<std::byte>& out) : out_(out) {}

  void raw(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::byte*>(p);
    out_.insert(out_.end(), b, b + n);
  }
  void cstring(std::string_view s) {
    s = s.substr(0, s.find('\0'));
    raw(s.data(), s.size());
    out_.push_back(std::byte{0});
  }
  // Samples as GWY's little-endian doubles (every float is exactly a double).
  void doubles(std::span<const Sample> v) {
    const std::size_t at = out_.size();
    out_.resize(at + v.size() * sizeof(double));
    std::byte* dst = out_.data() + at;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double d = v[i];
      std::memcpy(dst + sizeof(double) * i, &d, sizeof(double));
    }
  }
  template <class T>
  void le(T v) {
    raw(&v, sizeof v);  // x86-64 and arm64 hosts are little-endian, as GWY is
  }

  // Starts an object; returns the position of its size field for end_object.
  std::size_t begin_object(std::string_view type) {
    cstring(type);
    const std::size_t at = out_.size();
    le<std::uint32_t>(0);
    return at;
  }
  void end_object(std::size_t at) {
    const std::size_t size = out_.size() - at - 4;
    if (size > 0xffffffffu)
      throw InvalidParameter("gwy object size", static_cast<double>(size), "must fit 32 bits (4 GiB)");
    const auto s32 = static_cast<std::uint32_t>(size);
    std::memcpy(out_.data() + at, &s32, 4);
  }

  void comp_i(std::string_view name, std::int32_t v) {
    cstring(name);
    out_.push_back(std::byte{'i'});
    le(v);
  }
  void comp_d(std::string_view name, double v) {
    cstring(name);
    out_.push_back(std::byte{'d'});
    le(v);
  }
  void comp_s(std::string_view name, std::string_view v) {
    cstring(name);
    out_.push_back(std::byte{'s'});
    cstring(v);
  }
  void comp_o(std::string_view name) {
    cstring(name);
    out_.push_back(std::byte{'o'});
  }

  void unit(std::string_view name, std::string_view unitstr) {
    comp_o(name);
    const auto at = begin_object("GwySIUnit");
    comp_s("unitstr", unitstr);
    end_object(at);
  }

 private:
  std::vector<std::byte>& out_;
};

}  // namespace

std::vector<std::byte> write_gwy(std::span<const HeightMap> channels) {
  if (channels.empty()) throw InvalidParameter("channels", 0.0, "need at least one channel to write");
  std::set<int> ids;
  for (const auto& m : channels) {
    m.validate(fmt::format("channel {}", m.id));
    if (m.id < 0) throw InvalidParameter("channel id", m.id, "must be >= 0");
    if (!ids.insert(m.id).second) throw InvalidParameter("channel id", m.id, "appears twice");
  }
  std::size_t total = 64;
  for (const auto& m : channels) total += m.data.size() * 8 + 512;
  std::vector<std::byte> out;
  out.reserve(total);
  Serializer s(out);
  s.raw("GWYP", 4);
  const auto top = s.begin_object("GwyContainer");
  for (const auto& m : channels) {
    s.comp_o(fmt::format("/{}/data", m.id));
    const auto field = s.begin_object("GwyDataField");
    s.comp_i("xres", static_cast<std::int32_t>(m.xres));
    s.comp_i("yres", static_cast<std::int32_t>(m.yres));
    s.comp_d("xreal", m.xreal);
    s.comp_d("yreal", m.yreal);
    s.comp_d("xoff", m.xoff);
    s.comp_d("yoff", m.yoff);
    s.unit("si_unit_xy", m.xy_unit);
    s.unit("si_unit_z", m.z_unit);
    s.cstring("data");
    out.push_back(std::byte{'D'});
    s.le(static_cast<std::uint32_t>(m.data.size()));
    s.doubles(m.data);
    s.end_object(field);
    s.comp_s(fmt::format("/{}/data/title", m.id), m.title);
    if (!m.metadata.empty()) {
      s.comp_o(fmt::format("/{}/meta", m.id));
      const auto meta = s.begin_object("GwyContainer");
      for (const auto& [k, v] : m.metadata) s.comp_s(k, v);
      s.end_object(meta);
    }
  }
  s.end_object(top);
  return out;
}

void write_gwy_file(const std::filesystem::path& path, std::span<const HeightMap> channels) {
  const auto bytes = write_gwy(channels);
  write_file_bytes(path, bytes);
}

}  // namespace telenano::surface
