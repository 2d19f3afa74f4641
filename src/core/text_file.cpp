#include "telenano/core/text_file.hpp"

#include <fstream>
#include <sstream>

#include "telenano/core/error.hpp"

namespace telenano {

std::string read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw FileError(path.string(), "cannot be read: it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path.string(), "cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw FileError(path.string(), "cannot be read");
  return text.str();
}

}  // namespace telenano
