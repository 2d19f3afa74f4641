// A whole text file read into memory: what the TOML readers (experiment
// configurations, scene files) parse.
#pragma once

#include <filesystem>
#include <string>

namespace telenano {

// The file's bytes as they are. Throws FileError "<path>: cannot be opened",
// or "cannot be read" (a folder, a read error).
std::string read_text_file(const std::filesystem::path& path);

}  // namespace telenano
