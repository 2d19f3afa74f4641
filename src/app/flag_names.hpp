// The library names its parameters as its API does ("tip_height",
// "tip.E"); the command line shows the flag the user typed ("--tip-height",
// "--youngs-modulus"). One way to translate, for every command.
#pragma once

#include <initializer_list>
#include <span>
#include <string_view>
#include <utility>

#include "telenano/core/error.hpp"

namespace telenano::app {

// Library parameter name -> flag.
using FlagName = std::pair<std::string_view, std::string_view>;

// The flag for a library parameter name, or an empty view when `names` has none.
inline std::string_view flag_for(std::span<const FlagName> names, std::string_view parameter) noexcept {
  for (const auto& [name, flag] : names)
    if (name == parameter) return flag;
  return {};
}

// Runs `f` and returns what it returns; an InvalidParameter naming one of
// `names` leaves renamed to its flag (the value and the rule unchanged), any
// other error as it was.
template <class F>
decltype(auto) with_flag_names(std::span<const FlagName> names, F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const InvalidParameter& e) {
    const std::string_view flag = flag_for(names, e.parameter());
    if (flag.empty()) throw;
    throw e.renamed(flag);
  }
}
template <class F>
decltype(auto) with_flag_names(std::initializer_list<FlagName> names, F&& f) {
  return with_flag_names(std::span<const FlagName>(names.begin(), names.size()), std::forward<F>(f));
}

}  // namespace telenano::app
