#include "telenano/surface/read_png.hpp"

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstring>

#include <fmt/format.h>
#include <png.h>

#include "byte_cursor.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/file_bytes.hpp"

namespace telenano::surface {
namespace {

constexpr std::string_view kPngFormat = "png";

// libpng reports errors by longjmp. Everything that libpng touches lives in
// the frames below with trivial types only, so the jump skips no destructor;
// the message is copied into `error` and turned into an exception afterwards.
struct PngInput {
  const std::byte* data;
  std::size_t size;
  std::size_t pos;
  char error[256];
};

void on_error(png_structp png, png_const_charp msg) {
  auto* in = static_cast<PngInput*>(png_get_error_ptr(png));
  std::snprintf(in->error, sizeof in->error, "%s", msg);
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

void on_read(png_structp png, png_bytep out, png_size_t n) {
  auto* in = static_cast<PngInput*>(png_get_io_ptr(png));
  if (n > in->size - in->pos) png_error(png, "truncated PNG data");
  std::memcpy(out, in->data + in->pos, n);
  in->pos += n;
}

struct PngImage {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
};

// One pass over the PNG: its header into `img`, and with `rows` (already
// sized by the caller: height pointers into one buffer) its pixels as
// big-endian 16-bit or 8-bit gray. Returns false (message in in->error) on
// failure. The caller reads the header first, so that it can size `rows`.
bool png_read(PngInput* in, PngImage* img, png_bytep* rows) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, in, on_error, on_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, in, on_read);
  png_set_user_limits(png, 1u << 20, 1u << 20);
  png_read_info(png, info);
  img->width = png_get_image_width(png, info);
  img->height = png_get_image_height(png, info);
  img->bit_depth = png_get_bit_depth(png, info);
  img->color_type = png_get_color_type(png, info);
  if (rows != nullptr) {
    if (img->bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    png_set_strip_alpha(png);
    png_read_update_info(png, info);
    png_read_image(png, rows);
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

struct PngOutput {
  std::vector<std::byte>* out;
  char error[256];
};
void on_write(png_structp png, png_bytep data, png_size_t n) {
  auto* o = static_cast<PngOutput*>(png_get_io_ptr(png));
  const auto* b = reinterpret_cast<const std::byte*>(data);
  o->out->insert(o->out->end(), b, b + n);
}
void on_write_error(png_structp png, png_const_charp msg) {
  auto* o = static_cast<PngOutput*>(png_get_error_ptr(png));
  std::snprintf(o->error, sizeof o->error, "%s", msg);
  png_longjmp(png, 1);
}
void on_flush(png_structp) {}

bool png_write(PngOutput* o, png_uint_32 w, png_uint_32 h, PngLayout layout, png_bytep* rows) {
  const bool rgb = layout == PngLayout::kRgbFromRgba8;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, o, on_write_error, on_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, o, on_write, on_flush);
  png_set_IHDR(png, info, w, h, rgb ? 8 : 16, rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (rgb) png_set_filler(png, 0, PNG_FILLER_AFTER);  // on writing: strips the 4th byte of each pixel
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

int detect_png(std::span<const std::byte> head) noexcept {
  return detail::as_chars(head).starts_with("\x89PNG\r\n\x1a\n") ? 100 : 0;
}

SurfaceFile read_png(std::span<const std::byte> bytes, std::string_view name, const PngScale& scale) {
  if (!(std::isfinite(scale.xreal) && scale.xreal > 0)) {
    throw InvalidParameter("xreal", scale.xreal,
                           "a PNG has no physical size: give xreal [m] > 0 (e.g. FILE.png,xreal=1e-6,zmax=1e-8)");
  }
  if (!std::isfinite(scale.zmax) || !std::isfinite(scale.zmin)) {
    throw InvalidParameter("zmax", scale.zmax, "a PNG has no height scale: give finite zmin, zmax [m]");
  }
  auto fail = [&](std::string_view why) -> void { throw FormatError(name, kPngFormat, why); };
  if (detect_png(bytes) == 0) fail("no PNG signature");
  PngInput in{bytes.data(), bytes.size(), 0, {}};
  PngImage img;
  if (!png_read(&in, &img, nullptr)) fail(in.error[0] != 0 ? in.error : "cannot read the PNG header");
  if (img.color_type != PNG_COLOR_TYPE_GRAY && img.color_type != PNG_COLOR_TYPE_GRAY_ALPHA) {
    fail(fmt::format("colour type {} is not grayscale: a height map must be a gray PNG", img.color_type));
  }
  const std::size_t w = img.width, h = img.height;
  if (w == 0 || h == 0 || w > kMaxPixels / h) fail(fmt::format("{} x {} pixels is absurd", w, h));
  const std::size_t bpp = img.bit_depth == 16 ? 2 : 1;
  const std::size_t stride = w * bpp * (img.color_type == PNG_COLOR_TYPE_GRAY_ALPHA ? 2 : 1);
  std::vector<unsigned char> pixels(stride * h);
  std::vector<png_bytep> rows(h);
  for (std::size_t r = 0; r < h; ++r) rows[r] = pixels.data() + r * stride;
  in.pos = 0;
  in.error[0] = 0;
  if (!png_read(&in, &img, rows.data())) fail(in.error[0] != 0 ? in.error : "cannot read the PNG pixels");

  HeightMap m;
  m.title = "PNG";
  m.xres = w;
  m.yres = h;
  m.xreal = scale.xreal;
  m.yreal = std::isnan(scale.yreal) ? scale.xreal * static_cast<double>(h) / static_cast<double>(w) : scale.yreal;
  if (!(std::isfinite(m.yreal) && m.yreal > 0)) throw InvalidParameter("yreal", m.yreal, "must be finite and > 0");
  const double top = bpp == 2 ? 65535.0 : 255.0;
  const double k = (scale.zmax - scale.zmin) / top;
  m.data.resize(w * h);
  for (std::size_t r = 0; r < h; ++r) {
    for (std::size_t c = 0; c < w; ++c) {
      const unsigned char* p = rows[r] + c * bpp;
      const unsigned level = bpp == 2 ? (unsigned{p[0]} << 8 | p[1]) : p[0];
      m.data[r * w + c] = static_cast<Sample>(scale.zmin + static_cast<double>(level) * k);
    }
  }
  m.metadata.emplace_back("bit depth", std::to_string(img.bit_depth));
  return SurfaceFile::of_one(kPngFormat, std::move(m));
}

SurfaceFile read_png_file(const std::filesystem::path& path, const PngScale& scale) {
  MappedFile f(path);
  return read_png(f.bytes(), f.path(), scale);
}

std::vector<std::byte> write_png16(const HeightMap& map, double& zmin, double& zmax) {
  map.validate("png channel");
  if (map.xres > (1u << 20) || map.yres > (1u << 20)) {
    throw InvalidParameter("png size", static_cast<double>(std::max(map.xres, map.yres)), "must be <= 2^20 px a side");
  }
  std::tie(zmin, zmax) = map.z_range();
  const double span = zmax - zmin;
  std::vector<unsigned char> pixels(map.xres * map.yres * 2);
  for (std::size_t i = 0; i < map.data.size(); ++i) {
    const double t = span > 0 ? (map.data[i] - zmin) / span : 0.0;
    const auto level = static_cast<unsigned>(std::lround(std::clamp(t, 0.0, 1.0) * 65535.0));
    pixels[2 * i] = static_cast<unsigned char>(level >> 8);
    pixels[2 * i + 1] = static_cast<unsigned char>(level & 0xff);
  }
  std::vector<png_bytep> rows(map.yres);
  for (std::size_t r = 0; r < map.yres; ++r) rows[r] = pixels.data() + r * map.xres * 2;
  std::vector<std::byte> out;
  std::string error;
  if (!encode_png(static_cast<std::uint32_t>(map.xres), static_cast<std::uint32_t>(map.yres), PngLayout::kGray16,
                  rows.data(), out, error)) {
    throw InvalidParameter("png", error, "libpng could not encode the image");
  }
  return out;
}

bool encode_png(std::uint32_t width, std::uint32_t height, PngLayout layout, std::uint8_t* const* rows,
                std::vector<std::byte>& out, std::string& error) {
  PngOutput o{&out, {}};
  // libpng's API is not const-correct; it only reads the rows.
  if (png_write(&o, width, height, layout, const_cast<png_bytep*>(rows))) return true;
  error = o.error;
  return false;
}

}  // namespace telenano::surface
