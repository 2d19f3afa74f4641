#include "telenano/surface/file_bytes.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "temp_path.hpp"

namespace telenano::surface {
namespace {

TEST(FileBytes, WriteThenMapGivesTheSameBytes) {
  const auto path = test::temp_path("file_bytes_test.bin");
  const std::vector<std::byte> data{std::byte{1}, std::byte{0}, std::byte{255}};
  write_file_bytes(path, data);
  {
    MappedFile f(path);
    ASSERT_EQ(f.bytes().size(), 3u);
    EXPECT_EQ(f.bytes()[2], std::byte{255});
  }
  std::filesystem::remove(path);
}

TEST(FileBytes, MissingFileNamesThePath) {
  try {
    MappedFile f("/nonexistent/telenano.gwy");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), "/nonexistent/telenano.gwy");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
  EXPECT_THROW(MappedFile("/tmp"), FileError);
  EXPECT_THROW(write_file_bytes("/nonexistent/dir/x.gsf", {}), FileError);
}

}  // namespace
}  // namespace telenano::surface
