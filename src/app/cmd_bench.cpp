// `telenano bench NAME [--json]`: the speed figures each issue sets goals
// for, each measured next to its baseline in the same run.
#include "command.hpp"

namespace telenano::app {
namespace {

const RegisterCommand kBench("bench", [](CLI::App& parent) {
  auto* bench = parent.add_subcommand("bench", "Measure speed figures (percentiles, same-run baselines)");
  bench->require_subcommand(1, 1);
  auto& entries = bench_registry();
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& e : entries) e.add(*bench);
});

}  // namespace
}  // namespace telenano::app
