#include "telenano/surface/format_detect.hpp"

#include <array>
#include <cctype>

#include "telenano/surface/read_ascii.hpp"
#include "telenano/surface/read_gsf.hpp"
#include "telenano/surface/read_gwy.hpp"
#include "telenano/surface/read_nanoscope.hpp"
#include "telenano/surface/read_png.hpp"
#include "telenano/surface/read_sxm.hpp"

namespace telenano::surface {
namespace {

bool ext_is(std::string_view name, std::string_view ext) noexcept {
  if (name.size() < ext.size()) return false;
  const auto tail = name.substr(name.size() - ext.size());
  for (std::size_t i = 0; i < ext.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(tail[i])) != ext[i]) return false;
  }
  return true;
}

// NanoScope names its files NAME.000 ... NAME.999 or NAME.spm.
bool nanoscope_extension(std::string_view name) noexcept {
  if (ext_is(name, ".spm")) return true;
  if (name.size() < 4 || name[name.size() - 4] != '.') return false;
  for (std::size_t i = name.size() - 3; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return false;
  }
  return true;
}

}  // namespace

Detection detect_format(std::span<const std::byte> head, std::string_view file_name) noexcept {
  const std::array<Detection, 6> scores{{
      {Format::kGwy, detect_gwy(head) + (ext_is(file_name, ".gwy") ? 10 : 0)},
      {Format::kGsf, detect_gsf(head) + (ext_is(file_name, ".gsf") ? 10 : 0)},
      {Format::kNanoscope, detect_nanoscope(head) + (nanoscope_extension(file_name) ? 10 : 0)},
      {Format::kSxm, detect_sxm(head) + (ext_is(file_name, ".sxm") ? 10 : 0)},
      {Format::kPng, detect_png(head) + (ext_is(file_name, ".png") ? 10 : 0)},
      {Format::kAscii, detect_ascii(head) + (ext_is(file_name, ".txt") || ext_is(file_name, ".asc") ? 10 : 0)},
  }};
  Detection best;
  for (const auto& d : scores) {
    // An extension alone (score 10) is not evidence of content.
    if (d.score > 10 && d.score > best.score) best = d;
  }
  return best;
}

std::string_view format_name(Format f) noexcept {
  switch (f) {
    case Format::kGwy: return "gwy";
    case Format::kGsf: return "gsf";
    case Format::kNanoscope: return "nanoscope";
    case Format::kSxm: return "sxm";
    case Format::kAscii: return "ascii";
    case Format::kPng: return "png";
    case Format::kUnknown: break;
  }
  return "unknown";
}

}  // namespace telenano::surface
