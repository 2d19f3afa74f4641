#include "telenano/core/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "temp_path.hpp"

namespace telenano {
namespace {

TEST(TextFile, ReadsTheBytesAsTheyAreAndNamesAFileItCannotRead) {
  const auto path = test::temp_path("text.toml");
  const std::string text = std::string("a = 1\r\n# \xc2\xb5m\n") + std::string(1, '\0') + "tail";
  std::ofstream(path, std::ios::binary) << text;
  EXPECT_EQ(read_text_file(path), text);
  std::ofstream(path, std::ios::binary | std::ios::trunc);
  EXPECT_EQ(read_text_file(path), "");
  std::filesystem::remove(path);
  try {
    (void)read_text_file(path);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), path.string());
    EXPECT_NE(std::string(e.what()).find("cannot be opened"), std::string::npos);
  }
  const auto dir = test::temp_path("a-folder");
  std::filesystem::create_directories(dir);
  EXPECT_THROW((void)read_text_file(dir), FileError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace telenano
