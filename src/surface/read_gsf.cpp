#include "telenano/surface/read_gsf.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <fmt/format.h>

#include "byte_cursor.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/file_bytes.hpp"
#include "telenano/surface/units.hpp"
#include "text_header.hpp"

namespace telenano::surface {
namespace {
constexpr std::string_view kGsfFormat = "gsf";
constexpr std::string_view kMagic = "Gwyddion Simple Field 1.0\n";

// dst[i] = float32 LE at src + 4 i, times factor when Scale (the product is
// formed in double and rounded once to float, as converting, scaling and
// storing one sample at a time does); returns false when a result is not
// finite. On x86-64 (SSE2 is part of the baseline) eight samples per step;
// a float is not finite exactly when its exponent bits are all ones.
template <bool Scale>
bool convert(const std::byte* src, Sample* dst, std::size_t n, double factor) noexcept {
  bool finite = true;
  std::size_t i = 0;
  auto one = [&](std::size_t k) {
    float f;
    std::memcpy(&f, src + 4 * k, 4);
    if constexpr (Scale) f = static_cast<float>(static_cast<double>(f) * factor);
    finite = finite && std::isfinite(f);
    dst[k] = f;
  };
#if defined(__SSE2__)
  for (; i < n && (reinterpret_cast<std::uintptr_t>(dst + i) & 15) != 0; ++i) one(i);
  const __m128d k = _mm_set1_pd(factor);
  const __m128i exponent = _mm_set1_epi32(0x7f800000);
  __m128i bad = _mm_setzero_si128();  // lanes become all-ones once an exponent is all ones
  for (; i + 8 <= n; i += 8) {
    __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + 4 * i));
    __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + 4 * i + 16));
    if constexpr (Scale) {
      auto scale = [&](__m128i q) {
        const __m128 f = _mm_castsi128_ps(q);
        const __m128 lo = _mm_cvtpd_ps(_mm_mul_pd(_mm_cvtps_pd(f), k));
        const __m128 hi = _mm_cvtpd_ps(_mm_mul_pd(_mm_cvtps_pd(_mm_movehl_ps(f, f)), k));
        return _mm_castps_si128(_mm_movelh_ps(lo, hi));
      };
      a = scale(a);
      b = scale(b);
    }
    bad = _mm_or_si128(bad, _mm_cmpeq_epi32(_mm_and_si128(a, exponent), exponent));
    bad = _mm_or_si128(bad, _mm_cmpeq_epi32(_mm_and_si128(b, exponent), exponent));
    _mm_store_si128(reinterpret_cast<__m128i*>(dst + i), a);
    _mm_store_si128(reinterpret_cast<__m128i*>(dst + i + 4), b);
  }
  finite = finite && _mm_movemask_epi8(bad) == 0;
#endif
  for (; i < n; ++i) one(i);
  return finite;
}

bool convert_all(const std::byte* src, Sample* dst, std::size_t n, double factor) noexcept {
  return factor != 1.0 ? convert<true>(src, dst, n, factor) : convert<false>(src, dst, n, factor);
}
}  // namespace

int detect_gsf(std::span<const std::byte> head) noexcept {
  return detail::as_chars(head).starts_with(kMagic) ? 100 : 0;
}

namespace {
// The reader proper. Every check comes before `dest` is touched; the samples
// go into dest.data's storage when its capacity suffices.
void read_gsf_channel(std::span<const std::byte> bytes, std::string_view name, HeightMap& dest) {
  const std::string_view text = detail::as_chars(bytes);
  auto fail = [&](std::string_view why) -> void { throw FormatError(name, kGsfFormat, why); };
  if (!text.starts_with(kMagic)) fail("no 'Gwyddion Simple Field 1.0' magic line");
  const std::size_t nul = text.find('\0');
  if (nul == std::string_view::npos) fail("header has no NUL padding (truncated?)");
  // The padding makes the data start at a multiple of 4 with 1..4 NULs.
  const std::size_t data_start = (nul / 4 + 1) * 4;
  if (data_start > text.size()) fail("truncated in the header padding");
  for (std::size_t i = nul; i < data_start; ++i) {
    if (text[i] != '\0') fail(fmt::format("header padding byte {} is not NUL", i));
  }

  HeightMap m;
  m.xreal = m.yreal = 1.0;
  std::optional<std::size_t> xres, yres;
  std::string xy_unit, z_unit;
  std::string_view header = text.substr(kMagic.size(), nul - kMagic.size());
  std::size_t line_no = 1;
  while (!header.empty()) {
    const std::size_t eol = header.find('\n');
    const std::string_view line = detail::trim(header.substr(0, eol));
    header = eol == std::string_view::npos ? std::string_view{} : header.substr(eol + 1);
    ++line_no;
    if (line.empty()) continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos)
      fail(fmt::format("header line {} has no '=': '{}'", line_no, sanitize_text(line)));
    const std::string_view key = detail::trim(line.substr(0, eq));
    const std::string_view value = detail::trim(line.substr(eq + 1));
    auto number = [&]() {
      const auto v = detail::parse_double(value);
      if (!v || !std::isfinite(*v)) fail(fmt::format("{} = '{}': not a finite number", key, sanitize_text(value)));
      return *v;
    };
    auto count = [&]() {
      const auto v = detail::parse_size(value, kMaxPixels);
      if (!v || *v == 0) fail(fmt::format("{} = '{}': must be an integer in [1, 2^28]", key, sanitize_text(value)));
      return *v;
    };
    if (key == "XRes") {
      xres = count();
    } else if (key == "YRes") {
      yres = count();
    } else if (key == "XReal") {
      m.xreal = number();
    } else if (key == "YReal") {
      m.yreal = number();
    } else if (key == "XOffset") {
      m.xoff = number();
    } else if (key == "YOffset") {
      m.yoff = number();
    } else if (key == "Title") {
      m.title = std::string(value);
    } else if (key == "XYUnits") {
      xy_unit = std::string(value);
    } else if (key == "ZUnits") {
      z_unit = std::string(value);
    } else {
      m.metadata.emplace_back(std::string(key), std::string(value));
    }
  }
  if (!xres || !yres) fail("header lacks XRes or YRes");
  if (*xres > kMaxPixels / *yres) fail(fmt::format("XRes*YRes = {} x {} is absurd", *xres, *yres));
  if (!(m.xreal > 0.0)) fail(fmt::format("XReal = {}: must be > 0", m.xreal));
  if (!(m.yreal > 0.0)) fail(fmt::format("YReal = {}: must be > 0", m.yreal));
  m.xres = *xres;
  m.yres = *yres;
  const std::size_t n = m.xres * m.yres;
  const std::size_t have = text.size() - data_start;
  if (have != n * 4) {
    fail(
        fmt::format("data has {} bytes, XRes*YRes*4 = {} expected{}", have, n * 4, have < n * 4 ? " (truncated)" : ""));
  }
  const ParsedUnit uxy = parse_unit(xy_unit);
  const ParsedUnit uz = parse_unit(z_unit);
  m.xy_unit = uxy.base;
  m.z_unit = uz.base;
  m.xreal *= uxy.factor;
  m.yreal *= uxy.factor;
  m.xoff *= uxy.factor;
  m.yoff *= uxy.factor;

  // Reuse dest's storage (clear() first so that a reallocation copies nothing).
  m.data = std::move(dest.data);
  if (m.data.capacity() < n) m.data.clear();
  m.data.resize(n);
  // One pass: the float32 samples, the z unit's factor, and the finiteness
  // check; replace_non_finite's own pass is only needed when something is
  // not finite.
  if (!convert_all(bytes.data() + data_start, m.data.data(), n, uz.factor)) {
    try {
      replace_non_finite(m, name, kGsfFormat);
    } catch (...) {
      // No finite sample: dest becomes an empty map that keeps the storage.
      dest = HeightMap{};
      dest.data = std::move(m.data);
      dest.data.clear();
      throw;
    }
  }
  dest = std::move(m);
}
}  // namespace

SurfaceFile read_gsf(std::span<const std::byte> bytes, std::string_view name) {
  SurfaceFile out;
  out.format = std::string(kGsfFormat);
  out.channels.emplace_back();
  read_gsf_channel(bytes, name, out.channels.back());
  return out;
}

void read_gsf_into(std::span<const std::byte> bytes, std::string_view name, HeightMap& out) {
  read_gsf_channel(bytes, name, out);
}

void read_gsf_file_into(const std::filesystem::path& path, HeightMap& out) {
  MappedFile f(path);
  read_gsf_channel(f.bytes(), f.path(), out);
}

SurfaceFile read_gsf_file(const std::filesystem::path& path) {
  MappedFile f(path);
  return read_gsf(f.bytes(), f.path());
}

}  // namespace telenano::surface
