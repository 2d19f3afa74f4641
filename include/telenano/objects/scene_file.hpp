// Scene files: the objects of a scene as TOML ([[sphere]] and [[rod]]
// tables, SI units, frame S). docs/objects.md has the format.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "telenano/objects/scene.hpp"

namespace telenano::objects {

// Parses a scene file's text; `name` names it in messages. Throws
// FormatError (not TOML, a table or key we do not know, a value of the wrong
// type, a missing key) or InvalidParameter (validate() without an area: a
// size, a material). Never returns part of a scene.
Scene parse_scene(std::string_view text, const std::string& name);

// Reads and parses a scene file. Throws FileError when it cannot be read.
Scene load_scene(const std::filesystem::path& path);

// load_scene, then validate() against the substrate's area and rest_on()
// it: the scene as it lies on that substrate, or an exception naming the
// file, the object and the key.
Scene load_scene_on(const std::filesystem::path& path, const surface::HeightMap& substrate);

// The scene as a scene file's text: every sphere and rod, z left out (the
// objects rest on the substrate they are loaded with).
std::string format_scene(const Scene& scene);

// Writes format_scene() to `path` through a temporary file in the same
// folder, renamed over it: a failed write leaves the old file whole.
// Throws FileError.
void write_scene(const std::filesystem::path& path, const Scene& scene);

}  // namespace telenano::objects
