#include "telenano/surface/units.hpp"

#include <array>
#include <cmath>
#include <utility>

#include <fmt/format.h>

namespace telenano::surface {

bool si_prefix_exponent(std::string_view p, int& exponent) noexcept {
  static constexpr std::array<std::pair<std::string_view, int>, 13> kPrefixes{{{"y", -24},
                                                                               {"z", -21},
                                                                               {"a", -18},
                                                                               {"f", -15},
                                                                               {"p", -12},
                                                                               {"n", -9},
                                                                               {"u", -6},
                                                                               {"m", -3},
                                                                               {"c", -2},
                                                                               {"k", 3},
                                                                               {"M", 6},
                                                                               {"G", 9},
                                                                               {"T", 12}}};
  if (p == "~" || p == "\xb5" || p == "\xc2\xb5" || p == "\xce\xbc") {  // NanoScope ~, Latin-1 and UTF-8 micro signs
    exponent = -6;
    return true;
  }
  for (const auto& [name, e] : kPrefixes) {
    if (p == name) {
      exponent = e;
      return true;
    }
  }
  return false;
}

namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}
}  // namespace

ParsedUnit parse_unit(std::string_view unit) {
  unit = trim(unit);
  if (unit.empty()) return {"", 1.0, true};
  // Degrees: Gwyddion's "deg", NanoScope's Latin-1 masculine ordinal and degree signs, UTF-8 degree.
  if (unit == "deg" || unit == "\xba" || unit == "\xb0" || unit == "\xc2\xb0" || unit == "\xc2\xba") {
    return {"deg", 1.0, true};
  }
  if (unit == "rad") return {"rad", 1.0, true};
  static constexpr std::array<std::string_view, 9> kBase{"m", "A", "V", "N", "Hz", "s", "F", "Ohm", "W"};
  for (auto base : kBase) {
    if (unit == base) return {std::string(base), 1.0, true};
    if (unit.size() > base.size() && unit.substr(unit.size() - base.size()) == base) {
      int e = 0;
      if (si_prefix_exponent(unit.substr(0, unit.size() - base.size()), e)) {
        return {std::string(base), std::pow(10.0, e), true};
      }
    }
  }
  return {sanitize_text(unit), 1.0, false};
}

std::string sanitize_text(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    std::size_t len = 0;
    if (b >= 0x20 && b < 0x7f) {
      len = 1;
    } else if (b >= 0xc2 && b <= 0xdf) {
      len = 2;
    } else if (b >= 0xe0 && b <= 0xef) {
      len = 3;
    } else if (b >= 0xf0 && b <= 0xf4) {
      len = 4;
    }
    bool ok = len > 0 && i + len <= s.size();
    for (std::size_t k = 1; ok && k < len; ++k) {
      ok = (static_cast<unsigned char>(s[i + k]) & 0xc0) == 0x80;
    }
    if (ok && len == 3) {  // reject overlong and surrogate encodings
      const auto b1 = static_cast<unsigned char>(s[i + 1]);
      ok = !(b == 0xe0 && b1 < 0xa0) && !(b == 0xed && b1 >= 0xa0);
    }
    if (ok && len == 4) {
      const auto b1 = static_cast<unsigned char>(s[i + 1]);
      ok = !(b == 0xf0 && b1 < 0x90) && !(b == 0xf4 && b1 >= 0x90);
    }
    if (ok) {
      out.append(s.substr(i, len));
      i += len;
    } else {
      out += fmt::format("\\x{:02x}", b);
      ++i;
    }
  }
  return out;
}

}  // namespace telenano::surface
