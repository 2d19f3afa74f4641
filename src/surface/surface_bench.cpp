#include "telenano/surface/surface_bench.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "telenano/core/bench_timing.hpp"
#include "telenano/surface/read_gsf.hpp"
#include "telenano/surface/read_gwy.hpp"
#include "telenano/surface/sample_storage.hpp"
#include "telenano/surface/sampling.hpp"
#include "telenano/surface/synthetic.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "telenano/surface/write_gwy.hpp"

namespace telenano::surface {

SurfaceBenchFigures bench_surface_io(std::size_t n) {
  RoughParams rp;
  rp.xres = rp.yres = n;
  rp.xreal = rp.yreal = 10e-6;
  rp.correlation_length = 30e-9;
  const HeightMap map = make_rough(rp);

  const auto dir = std::filesystem::temp_directory_path() / fmt::format("telenano-bench-{}", ::getpid());
  std::filesystem::create_directories(dir);
  const auto gsf = dir / "bench.gsf", gwy = dir / "bench.gwy";
  write_gsf_file(gsf, map);
  write_gwy_file(gwy, std::span(&map, 1));
  SurfaceBenchFigures f;
  f.gsf_bytes = static_cast<double>(std::filesystem::file_size(gsf));
  f.gwy_bytes = static_cast<double>(std::filesystem::file_size(gwy));

  // Warm the page cache, then time whole reads (open, map, convert, free).
  do_not_optimize(read_gsf_file(gsf).channels.front().data[0]);
  do_not_optimize(read_gwy_file(gwy).channels.front().data[0]);
  // memcpy of the same byte count as the .gsf between touched buffers, in a
  // block of its own (interleaved with the reads it would pay for their
  // dirty lines and run slower: a weaker baseline), before and after the
  // reads; the faster of the two medians is the baseline.
  const auto bytes = static_cast<std::size_t>(f.gsf_bytes);
  auto src = std::make_unique<char[]>(bytes), dst = std::make_unique<char[]>(bytes);
  std::memset(src.get(), 1, bytes);
  std::memset(dst.get(), 2, bytes);
  auto memcpy_block = [&] {
    return median_seconds(
        [&] {
          std::memcpy(dst.get(), src.get(), bytes);
          do_not_optimize(dst[bytes / 2]);
        },
        9);
  };
  const double t_memcpy_before = memcpy_block();
  f.t_gsf = median_seconds([&] { do_not_optimize(read_gsf_file(gsf).channels.front().data[7]); }, 9);
  // Reloading into a map that already has its (touched) storage: a separate
  // figure, not the goal's.
  HeightMap reused;
  read_gsf_file_into(gsf, reused);
  f.t_reuse = median_seconds(
      [&] {
        read_gsf_file_into(gsf, reused);
        do_not_optimize(reused.data[7]);
      },
      9);
  f.t_gwy = median_seconds([&] { do_not_optimize(read_gwy_file(gwy).channels.front().data[7]); }, 7);
  f.t_memcpy = std::min(t_memcpy_before, memcpy_block());
  // Fresh memory on both sides: no kept block, and a memcpy into a block
  // of the map's size just allocated (the same huge-page storage).
  f.t_gsf_fresh = median_seconds(
      [&] {
        detail::release_kept_samples();
        do_not_optimize(read_gsf_file(gsf).channels.front().data[7]);
      },
      7);
  f.t_memcpy_fresh = median_seconds(
      [&] {
        detail::release_kept_samples();
        HeightData fresh(bytes / sizeof(Sample));
        std::memcpy(fresh.data(), src.get(), bytes);
        do_not_optimize(fresh[bytes / 8]);
      },
      7);
  detail::release_kept_samples();

  // The haptic loop samples near the tip: points in a 1 um square (the
  // figure the goal is about); points spread over the whole 128 MiB map give
  // the cache-cold cost for comparison.
  std::mt19937_64 rng(7);
  auto points = [&](double w, double h) {
    std::vector<std::pair<double, double>> pts(4096);
    for (auto& p : pts) {
      p.first = 0.3 * map.xreal + static_cast<double>(rng() >> 11) * 0x1.0p-53 * w;
      p.second = 0.3 * map.yreal + static_cast<double>(rng() >> 11) * 0x1.0p-53 * h;
    }
    return pts;
  };
  auto time_points = [&](const std::vector<std::pair<double, double>>& pts) {
    return median_ns_per_call(
        [&](std::size_t i) {
          const auto& p = pts[i & 4095];
          do_not_optimize(sample_bilinear(map, p.first, p.second).z);
        },
        1u << 20);
  };
  f.sample_bilinear_ns = time_points(points(std::min(1e-6, 0.7 * map.xreal), std::min(1e-6, 0.7 * map.yreal)));
  f.sample_bilinear_cold_ns = time_points(points(0.7 * map.xreal, 0.7 * map.yreal));

  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return f;
}

}  // namespace telenano::surface
