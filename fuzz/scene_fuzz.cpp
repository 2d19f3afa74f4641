// libFuzzer target: parse_scene on arbitrary bytes must return a scene that
// validates and writes back to the same scene, or throw telenano::Error.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string_view>

#include "telenano/core/error.hpp"
#include "telenano/objects/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace telenano::objects;
  Scene s;
  try {
    s = parse_scene(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.toml");
  } catch (const telenano::Error&) {
    return 0;
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  validate(s, {-kInf, kInf, -kInf, kInf}, "fuzzed scene");  // must not throw: parse_scene validated it
  const std::string text = format_scene(s);
  if (format_scene(parse_scene(text, "fuzz-written.toml")) != text) std::abort();
  return 0;
}
