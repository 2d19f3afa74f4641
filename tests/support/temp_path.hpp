// Files a test writes go to the temporary folder, named for the test process
// so that parallel ctest runs never share one.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace telenano::test {

// <tmp>/telenano-<pid>-<name>
inline std::filesystem::path temp_path(std::string_view name) {
  return std::filesystem::temp_directory_path() /
         ("telenano-" + std::to_string(::getpid()) + "-" + std::string(name));
}

}  // namespace telenano::test
