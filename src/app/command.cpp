#include "command.hpp"

#include <iostream>
#include <memory>

namespace telenano::app {

std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> entries;
  return entries;
}

std::vector<CommandEntry>& bench_registry() {
  static std::vector<CommandEntry> entries;
  return entries;
}

RegisterCommand::RegisterCommand(std::string name, AddCommand add) {
  command_registry().push_back({std::move(name), std::move(add)});
}

RegisterBench::RegisterBench(std::string name, AddCommand add) {
  bench_registry().push_back({std::move(name), std::move(add)});
}

RegisterBench::RegisterBench(std::string name, std::string description, std::string keys,
                             std::function<void(bool json)> run)
    : RegisterBench(name, [name, description, keys, run](CLI::App& parent) {
        auto json = std::make_shared<bool>(false);
        auto* cmd = parent.add_subcommand(name, description);
        cmd->add_flag("--json", *json, "Print JSON {" + keys + "}");
        cmd->callback([json, run] { run(*json); });
      }) {}

void print_json(const nlohmann::json& doc) { std::cout << doc.dump(2) << '\n'; }

}  // namespace telenano::app
