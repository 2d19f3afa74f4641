// `telenano bench surface [--json]`: reading a 4096 x 4096 .gsf (64 MiB) and
// .gwy (128 MiB) from the page cache against the memcpy rate of the same
// machine in the same run (goal: gsf >= 50 % of memcpy), and the cost of one
// bilinear sample (goal <= 50 ns).
//
// The reads free each map before the next, as a program reloading a scan
// does, so the sample storage comes back from the kept blocks
// (sample_storage.hpp) like memcpy's already-touched buffers. Reads into
// fresh memory, which pay the kernel's page faults and zeroing, are timed
// apart against a memcpy into fresh memory of the same size.
#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <unistd.h>
#include <vector>

#include <fmt/format.h>

#include "bench_util.hpp"
#include "command.hpp"
#include "telenano/surface/read_gsf.hpp"
#include "telenano/surface/read_gwy.hpp"
#include "telenano/surface/sampling.hpp"
#include "telenano/surface/synthetic.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "telenano/surface/write_gwy.hpp"

namespace telenano::app {
namespace {

template <class F>
double median_seconds(F&& body, int repeats) {
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    body();
    const auto t1 = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double>(t1 - t0).count());
  }
  return percentile(std::move(t), 0.5);
}

void run_bench_surface(bool json, std::size_t n) {
  surface::RoughParams rp;
  rp.xres = rp.yres = n;
  rp.xreal = rp.yreal = 10e-6;
  rp.correlation_length = 30e-9;
  const surface::HeightMap map = surface::make_rough(rp);

  const auto dir = std::filesystem::temp_directory_path() / fmt::format("telenano-bench-{}", ::getpid());
  std::filesystem::create_directories(dir);
  const auto gsf = dir / "bench.gsf", gwy = dir / "bench.gwy";
  surface::write_gsf_file(gsf, map);
  surface::write_gwy_file(gwy, std::span(&map, 1));
  const double gsf_bytes = static_cast<double>(std::filesystem::file_size(gsf));
  const double gwy_bytes = static_cast<double>(std::filesystem::file_size(gwy));

  // Warm the page cache, then time whole reads (open, map, convert, free).
  do_not_optimize(surface::read_gsf_file(gsf).channels.front().data[0]);
  do_not_optimize(surface::read_gwy_file(gwy).channels.front().data[0]);
  // memcpy of the same byte count as the .gsf between touched buffers, in a
  // block of its own (interleaved with the reads it would pay for their
  // dirty lines and run slower: a weaker baseline), before and after the
  // reads; the faster of the two medians is the baseline.
  const auto bytes = static_cast<std::size_t>(gsf_bytes);
  auto src = std::make_unique<char[]>(bytes), dst = std::make_unique<char[]>(bytes);
  std::memset(src.get(), 1, bytes);
  std::memset(dst.get(), 2, bytes);
  auto memcpy_block = [&] {
    return median_seconds([&] {
      std::memcpy(dst.get(), src.get(), bytes);
      do_not_optimize(dst[bytes / 2]);
    }, 9);
  };
  const double t_memcpy_before = memcpy_block();
  const double t_gsf = median_seconds([&] { do_not_optimize(surface::read_gsf_file(gsf).channels.front().data[7]); }, 9);
  // Reloading into a map that already has its (touched) storage: a separate
  // figure, not the goal's.
  surface::HeightMap reused;
  surface::read_gsf_file_into(gsf, reused);
  const double t_reuse = median_seconds([&] {
    surface::read_gsf_file_into(gsf, reused);
    do_not_optimize(reused.data[7]);
  }, 9);
  const double t_gwy = median_seconds([&] { do_not_optimize(surface::read_gwy_file(gwy).channels.front().data[7]); }, 7);
  const double t_memcpy = std::min(t_memcpy_before, memcpy_block());
  // Fresh memory on both sides: no kept block, and a memcpy into a block
  // of the map's size just allocated (the same huge-page storage).
  const double t_gsf_fresh = median_seconds([&] {
    surface::detail::release_kept_samples();
    do_not_optimize(surface::read_gsf_file(gsf).channels.front().data[7]);
  }, 7);
  const double t_memcpy_fresh = median_seconds([&] {
    surface::detail::release_kept_samples();
    surface::HeightData fresh(bytes / sizeof(surface::Sample));
    std::memcpy(fresh.data(), src.get(), bytes);
    do_not_optimize(fresh[bytes / 8]);
  }, 7);
  surface::detail::release_kept_samples();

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
    return median_ns_per_call([&](std::size_t i) {
      const auto& p = pts[i & 4095];
      do_not_optimize(surface::sample_bilinear(map, p.first, p.second).z);
    }, 1u << 20);
  };
  const double ns = time_points(points(std::min(1e-6, 0.7 * map.xreal), std::min(1e-6, 0.7 * map.yreal)));
  const double ns_cold = time_points(points(0.7 * map.xreal, 0.7 * map.yreal));

  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  const double mb = 1e6;
  const double gsf_rate = gsf_bytes / t_gsf / mb, gwy_rate = gwy_bytes / t_gwy / mb;
  const double mem_rate = gsf_bytes / t_memcpy / mb, reuse_rate = gsf_bytes / t_reuse / mb;
  const double fresh_rate = gsf_bytes / t_gsf_fresh / mb, mem_fresh_rate = gsf_bytes / t_memcpy_fresh / mb;
  if (json) {
    print_json({{"gsf_read_MBps", gsf_rate},
                {"gwy_read_MBps", gwy_rate},
                {"memcpy_MBps", mem_rate},
                {"gsf_vs_memcpy", gsf_rate / mem_rate},
                {"gsf_read_reuse_MBps", reuse_rate},
                {"gsf_reuse_vs_memcpy", reuse_rate / mem_rate},
                {"gsf_read_fresh_MBps", fresh_rate},
                {"memcpy_fresh_MBps", mem_fresh_rate},
                {"gsf_fresh_vs_memcpy_fresh", fresh_rate / mem_fresh_rate},
                {"sample_bilinear_ns", ns},
                {"sample_bilinear_cold_ns", ns_cold},
                {"map_px", n}});
    return;
  }
  std::cout << fmt::format("{} x {} map\n  gsf read   {:8.0f} MB/s ({:.0f} % of memcpy; goal >= 50 %)\n"
                           "  gsf reload {:8.0f} MB/s into an existing map ({:.0f} % of memcpy)\n"
                           "  gwy read   {:8.0f} MB/s\n  memcpy     {:8.0f} MB/s\n"
                           "  fresh memory: gsf read {:.0f} MB/s, memcpy {:.0f} MB/s ({:.0f} %)\n"
                           "  bilinear   {:8.1f} ns/sample near the tip (goal <= 50 ns), {:.1f} ns spread over the map\n",
                           n, n, gsf_rate, 100 * gsf_rate / mem_rate, reuse_rate, 100 * reuse_rate / mem_rate, gwy_rate, mem_rate,
                           fresh_rate, mem_fresh_rate, 100 * fresh_rate / mem_fresh_rate, ns, ns_cold);
}

const RegisterBench kBenchSurface("surface", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand("surface", "Surface I/O and sampling: gsf/gwy read rate vs memcpy, bilinear sample cost");
  auto json = std::make_shared<bool>(false);
  auto n = std::make_shared<std::size_t>(4096);
  cmd->add_flag("--json", *json, "Print JSON {gsf_read_MBps, gwy_read_MBps, memcpy_MBps, sample_bilinear_ns}");
  cmd->add_option("--size", *n, "Map side [px] (default 4096: a 64 MiB .gsf)")->check(CLI::Range(16, 8192));
  cmd->callback([json, n] { run_bench_surface(*json, *n); });
});

}  // namespace
}  // namespace telenano::app
