#include "telenano/surface/load_surface.hpp"

#include <cmath>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/surface/file_bytes.hpp"
#include "telenano/surface/format_detect.hpp"
#include "telenano/surface/gwyddion_bridge.hpp"
#include "telenano/surface/read_ascii.hpp"
#include "telenano/surface/read_gsf.hpp"
#include "telenano/surface/read_gwy.hpp"
#include "telenano/surface/read_nanoscope.hpp"
#include "telenano/surface/read_png.hpp"
#include "telenano/surface/read_sxm.hpp"
#include "telenano/surface/synthetic.hpp"
#include "text_header.hpp"

namespace telenano::surface {
namespace {

void split_options(std::string_view rest, std::map<std::string, std::string>& params) {
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string_view item = detail::trim(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0) {
      throw InvalidParameter("surface", item, "an option must read key=value");
    }
    const std::string key(detail::trim(item.substr(0, eq)));
    if (!params.emplace(key, std::string(detail::trim(item.substr(eq + 1)))).second) {
      throw InvalidParameter("surface", key, "option given twice");
    }
  }
}

double number(const std::map<std::string, std::string>& params, const std::string& key, double fallback) {
  const auto it = params.find(key);
  if (it == params.end()) return fallback;
  const auto v = detail::parse_double(it->second);
  if (!v || !std::isfinite(*v)) throw InvalidParameter(key, it->second, "not a finite number");
  return *v;
}

}  // namespace

SurfaceSpec parse_surface_spec(std::string_view spec) {
  SurfaceSpec out;
  if (detail::trim(spec).empty()) throw InvalidParameter("surface", spec, "empty surface spec");
  if (spec.starts_with("synthetic:")) {
    out.synthetic = true;
    const std::string_view rest = spec.substr(10);
    const auto comma = rest.find(',');
    out.target = std::string(detail::trim(rest.substr(0, comma)));
    if (comma != std::string_view::npos) split_options(rest.substr(comma + 1), out.params);
    return out;
  }
  std::error_code ec;
  const auto comma = spec.find(',');
  if (comma == std::string_view::npos || std::filesystem::exists(std::filesystem::path(spec), ec)) {
    out.target = std::string(spec);
    return out;
  }
  out.target = std::string(spec.substr(0, comma));
  split_options(spec.substr(comma + 1), out.params);
  return out;
}

SurfaceFile read_surface_file(const std::filesystem::path& path, const std::map<std::string, std::string>& params) {
  static const std::map<std::string, int> kKnown{{"format", 0}, {"xreal", 0}, {"yreal", 0},
                                                 {"zmin", 0},   {"zmax", 0},  {"z_unit", 0}};
  for (const auto& [k, v] : params) {
    if (!kKnown.count(k)) {
      throw InvalidParameter(k, v, "unknown file option (known: format, xreal, yreal, zmin, zmax, z_unit)");
    }
  }
  std::string forced;
  if (auto it = params.find("format"); it != params.end()) forced = it->second;
  if (forced == "gwyddion") return read_via_gwyddion(path);

  MappedFile file(path);
  const auto bytes = file.bytes();
  Format fmt = Format::kUnknown;
  if (!forced.empty()) {
    for (Format f : {Format::kGwy, Format::kGsf, Format::kNanoscope, Format::kSxm, Format::kAscii, Format::kPng}) {
      if (format_name(f) == forced) fmt = f;
    }
    if (fmt == Format::kUnknown) {
      throw InvalidParameter("format", forced, "must be gwy, gsf, nanoscope, sxm, ascii, png or gwyddion");
    }
  } else {
    fmt = detect_format(bytes.first(std::min<std::size_t>(bytes.size(), 4096)), file.path()).format;
  }
  switch (fmt) {
    case Format::kGwy: return read_gwy(bytes, file.path());
    case Format::kGsf: return read_gsf(bytes, file.path());
    case Format::kNanoscope: return read_nanoscope(bytes, file.path());
    case Format::kSxm: return read_sxm(bytes, file.path());
    case Format::kAscii: {
      AsciiOptions o;
      o.xreal = number(params, "xreal", o.xreal);
      o.yreal = number(params, "yreal", o.yreal);
      if (auto it = params.find("z_unit"); it != params.end()) o.z_unit = it->second;
      return read_ascii(bytes, file.path(), o);
    }
    case Format::kPng: {
      PngScale s;
      s.xreal = number(params, "xreal", s.xreal);
      s.yreal = number(params, "yreal", s.yreal);
      s.zmin = number(params, "zmin", s.zmin);
      s.zmax = number(params, "zmax", s.zmax);
      return read_png(bytes, file.path(), s);
    }
    case Format::kUnknown: break;
  }
  if (bytes.empty()) throw FormatError(file.path(), "unknown", "empty file");
  if (!find_gwyddion()) {
    throw FileError(file.path(),
                    "not a format telenano reads (gwy, gsf, NanoScope, sxm, ASCII matrix, PNG), and gwyddion, which "
                    "would convert it, is not installed (apt install gwyddion)");
  }
  return read_via_gwyddion(path);
}

SurfaceFile load_surface(std::string_view spec) {
  const SurfaceSpec s = parse_surface_spec(spec);
  if (s.synthetic) {
    SurfaceFile f;
    f.format = "synthetic";
    f.channels.push_back(make_synthetic(s.target, s.params));
    return f;
  }
  return read_surface_file(s.target, s.params);
}

}  // namespace telenano::surface
