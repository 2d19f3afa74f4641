// `telenano bench deform [--json]`: one elastic deformation update (restore
// the last patch, write the new one) on 200, 1024 and 4096 px scans of the
// same 1 nm pitch, against a full-grid recompute of the 1024 px scan in the
// same run. Goal: every update <= 50 us, whatever the scan size.
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "bench_util.hpp"
#include "command.hpp"
#include "telenano/deformation/elastic_reference.hpp"
#include "telenano/deformation/surface_deformer.hpp"

namespace telenano::app {
namespace {

constexpr double kPitch = 1e-9;             // [m]
constexpr double kContactRadius = 10e-9;    // a [m]: Si tip on polystyrene near 100 nN
constexpr double kDepth = 3e-9;             // d0 [m]

surface::HeightMap bench_scan(std::size_t n) {
  const double side = static_cast<double>(n) * kPitch;
  surface::HeightMap m = surface::make_height_map(n, n, side, side);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c)
      m.set(r, c, 1e-9 * std::sin(0.05 * static_cast<double>(c)) * std::cos(0.03 * static_cast<double>(r)));
  return m;
}

// The tip circling 40 nm around the centre: every update moves the patch.
deformation::TipContact contact_at(std::size_t n, std::size_t i) {
  const double centre = 0.5 * static_cast<double>(n) * kPitch;
  const double t = 0.01 * static_cast<double>(i);
  return {centre + 40e-9 * std::cos(t), centre + 40e-9 * std::sin(t), kDepth, kContactRadius};
}

double update_us(std::size_t n) {
  deformation::SurfaceDeformer d(bench_scan(n), {});
  return 1e-3 * median_ns_per_call([&](std::size_t i) {
    const deformation::DeformationUpdate u = d.touch(contact_at(n, i));
    do_not_optimize(u.written.rows);
  }, 2000);
}

double full_recompute_us(std::size_t n) {
  const surface::HeightMap scan = bench_scan(n);
  surface::HeightMap out = scan;
  const deformation::RuleParams rp{deformation::kSpreadPerContactRadius, 0.5 * kPitch};
  return 1e-3 * median_ns_per_call([&](std::size_t i) {
    const deformation::RuleSet rules = deformation::make_rules(scan, contact_at(n, i), rp);
    deformation::apply_rules_full(scan, rules, out);
    do_not_optimize(out.data[i % out.data.size()]);
  }, 1, 9);
}

void run_bench_deform(bool json) {
  const double u200 = update_us(200), u1024 = update_us(1024), u4096 = update_us(4096);
  const double full = full_recompute_us(1024);
  if (json) {
    print_json({{"update_us_200", u200}, {"update_us_1024", u1024}, {"update_us_4096", u4096},
                {"full_recompute_us_1024", full}});
    return;
  }
  std::cout << fmt::format(
      "elastic update, a = 10 nm, 1 nm pixels (goal <= 50 us each):\n"
      "  200 x 200    {:8.2f} us\n  1024 x 1024  {:8.2f} us\n  4096 x 4096  {:8.2f} us\n"
      "full-grid recompute 1024 x 1024: {:.0f} us ({:.0f}x the update)\n",
      u200, u1024, u4096, full, full / u1024);
}

const RegisterBench kBenchDeform("deform", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand(
      "deform", "Fuzzy deformation update on 200/1024/4096 px scans vs a full-grid recompute");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json,
                "Print JSON {update_us_200, update_us_1024, update_us_4096, full_recompute_us_1024}");
  cmd->callback([json] { run_bench_deform(*json); });
});

}  // namespace
}  // namespace telenano::app
