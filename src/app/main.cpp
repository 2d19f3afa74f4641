// The telenano command. Exit codes: 0 success, 2 bad input (a parameter out
// of range, a file that cannot be read, a usage error), 1 internal error.
#include <algorithm>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "command.hpp"
#include "telenano/core/error.hpp"

int main(int argc, char** argv) {
  using telenano::app::command_registry;
  CLI::App app{
      "telenano: haptic teleoperation at the nanoscale (AFM probe, scaled bilateral control, "
      "nano-physics). SI units throughout.",
      "telenano"};
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", "telenano 0.1.0");

  auto& entries = command_registry();
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& e : entries) e.add(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "telenano: " << e.what() << "\n(run 'telenano --help' for usage)\n";
    return 2;
  } catch (const telenano::Error& e) {
    std::cerr << "telenano: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "telenano: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
