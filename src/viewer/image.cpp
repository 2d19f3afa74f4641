#include "telenano/viewer/image.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <png.h>

#include "telenano/core/error.hpp"
#include "telenano/surface/read_png.hpp"

namespace telenano::viewer {

void write_png(const std::filesystem::path& path, const RgbaImage& image) {
  const std::string name = path.string();
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    throw FileError(name, "no image to write");
  std::vector<std::uint8_t*> rows(static_cast<std::size_t>(image.height));
  auto* base = const_cast<std::uint8_t*>(image.pixels.data());  // encode_png only reads the rows
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = base + y * static_cast<std::size_t>(image.width) * 4;
  std::vector<std::byte> bytes;
  std::string error;
  if (!surface::encode_png(static_cast<std::uint32_t>(image.width), static_cast<std::uint32_t>(image.height),
                           surface::PngLayout::kRgbFromRgba8, rows.data(), bytes, error))
    throw FileError(name, "libpng could not encode the image: " + error);

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw FileError(name, std::strerror(errno));
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw FileError(name, "could not write the PNG data");
}

RgbaImage read_png(const std::filesystem::path& path) {
  const std::string name = path.string();
  // libpng's simplified API: it converts every colour type and bit depth to
  // the format asked for, and reports errors in `message` (no longjmp here).
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, name.c_str()) == 0) throw FileError(name, png.message);
  constexpr png_uint_32 kMaxSide = 16384;  // [px]
  if (png.width > kMaxSide || png.height > kMaxSide) {
    png_image_free(&png);
    throw FileError(name, fmt::format("{} x {} px: larger than {} px a side", png.width, png.height, kMaxSide));
  }
  png.format = PNG_FORMAT_RGBA;
  RgbaImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr) == 0) throw FileError(name, png.message);
  return image;
}

}  // namespace telenano::viewer
