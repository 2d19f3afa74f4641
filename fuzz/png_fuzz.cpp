// libFuzzer target: read_png (with a fixed physical scale) on arbitrary
// bytes must return a valid surface or throw telenano::Error.
#include <cstddef>
#include <cstdint>
#include <span>

#include "telenano/core/error.hpp"
#include "telenano/surface/read_png.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto f =
        telenano::surface::read_png(std::as_bytes(std::span(data, size)), "fuzz.png", {.xreal = 1e-6, .zmax = 1e-8});
    for (const auto& c : f.channels) c.validate("fuzzed channel");
  } catch (const telenano::Error&) {
  }
  return 0;
}
