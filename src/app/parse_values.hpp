// Parsing of the comma-separated numbers the viewer's flags take
// ("X,Y,Z" in metres, "FX,FY,FZ" in newtons, "WxH" in pixels). Throws
// InvalidParameter naming the flag and what it expects.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>

#include "telenano/core/error.hpp"

namespace telenano::app {

// Exactly N finite numbers separated by `sep`.
template <std::size_t N>
std::array<double, N> parse_numbers(std::string_view flag, const std::string& text, char sep,
                                    std::string_view expects) {
  std::array<double, N> out{};
  std::size_t pos = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t end = i + 1 < N ? text.find(sep, pos) : text.size();
    if (end == std::string::npos) throw InvalidParameter(flag, text, expects);
    const std::string part = text.substr(pos, end - pos);
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !std::isfinite(v)) throw InvalidParameter(flag, text, expects);
    out[i] = v;
    pos = end + 1;
  }
  return out;  // a surplus separator ends up inside the last part, which then fails to parse
}

}  // namespace telenano::app
