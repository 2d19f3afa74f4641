// Registration of the telenano command's subcommands.
//
// Each cmd_*.cpp file defines one subcommand and registers it with a static
// RegisterCommand object; bench_*.cpp files register benchmarks under
// `telenano bench`. Keeps main.cpp free of a list that every feature edits.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace telenano::app {

// Adds a subcommand (with its options and callback) to `parent`.
using AddCommand = std::function<void(CLI::App& parent)>;

struct CommandEntry {
  std::string name;  // subcommand name, used for ordering the help text
  AddCommand add;
};

// Top-level subcommands: telenano <name> ...
std::vector<CommandEntry>& command_registry();
// Benchmarks: telenano bench <name> ...
std::vector<CommandEntry>& bench_registry();

struct RegisterCommand {
  RegisterCommand(std::string name, AddCommand add);
};
struct RegisterBench {
  RegisterBench(std::string name, AddCommand add);
  // A benchmark whose one flag is --json: run(json). `keys` lists the JSON's
  // keys for the help text.
  RegisterBench(std::string name, std::string description, std::string keys, std::function<void(bool json)> run);
};

// Prints a JSON document on stdout (2-space indent, full double precision).
void print_json(const nlohmann::json& doc);

}  // namespace telenano::app
