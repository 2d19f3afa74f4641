// `telenano bench surface [--json]`: the surface module's I/O and sampling
// figures (surface/surface_bench.hpp) for a 4096 x 4096 map by default.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "telenano/surface/surface_bench.hpp"

namespace telenano::app {
namespace {

void run_bench_surface(bool json, std::size_t n) {
  const surface::SurfaceBenchFigures f = surface::bench_surface_io(n);
  const double gsf_bytes = f.gsf_bytes, gwy_bytes = f.gwy_bytes;
  const double t_gsf = f.t_gsf, t_gwy = f.t_gwy, t_memcpy = f.t_memcpy, t_reuse = f.t_reuse;
  const double t_gsf_fresh = f.t_gsf_fresh, t_memcpy_fresh = f.t_memcpy_fresh;
  const double ns = f.sample_bilinear_ns, ns_cold = f.sample_bilinear_cold_ns;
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
  std::cout << fmt::format(
      "{} x {} map\n  gsf read   {:8.0f} MB/s ({:.0f} % of memcpy; goal >= 50 %)\n"
      "  gsf reload {:8.0f} MB/s into an existing map ({:.0f} % of memcpy)\n"
      "  gwy read   {:8.0f} MB/s\n  memcpy     {:8.0f} MB/s\n"
      "  fresh memory: gsf read {:.0f} MB/s, memcpy {:.0f} MB/s ({:.0f} %)\n"
      "  bilinear   {:8.1f} ns/sample near the tip (goal <= 50 ns), {:.1f} ns spread over the map\n",
      n, n, gsf_rate, 100 * gsf_rate / mem_rate, reuse_rate, 100 * reuse_rate / mem_rate, gwy_rate, mem_rate,
      fresh_rate, mem_fresh_rate, 100 * fresh_rate / mem_fresh_rate, ns, ns_cold);
}

const RegisterBench kBenchSurface("surface", [](CLI::App& parent) {
  auto* cmd =
      parent.add_subcommand("surface", "Surface I/O and sampling: gsf/gwy read rate vs memcpy, bilinear sample cost");
  auto json = std::make_shared<bool>(false);
  auto n = std::make_shared<std::size_t>(4096);
  cmd->add_flag("--json", *json, "Print JSON {gsf_read_MBps, gwy_read_MBps, memcpy_MBps, sample_bilinear_ns}");
  cmd->add_option("--size", *n, "Map side [px] (default 4096: a 64 MiB .gsf)")->check(CLI::Range(16, 8192));
  cmd->callback([json, n] { run_bench_surface(*json, *n); });
});

}  // namespace
}  // namespace telenano::app
