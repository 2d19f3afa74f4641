// Runs the real telenano executable for CLI tests and captures its output.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "temp_path.hpp"

namespace telenano::test {

struct CliResult {
  int exit_code = -1;   // the process's exit status (-1 when it did not exit normally)
  std::string out;      // everything written to stdout
  std::string err;      // everything written to stderr
};

// Runs `exe args...` without a shell (arguments are passed verbatim).
CliResult run_cli(const std::string& exe, const std::vector<std::string>& args);

// A command started in the background (to signal it while it runs).
struct CliProcess {
  int pid = -1;
  int out_fd = -1;     // -1 once the command closed it
  int err_fd = -1;
  std::string out_seen;  // what wait_for_stderr() has read so far
  std::string err_seen;
};
CliProcess start_cli(const std::string& exe, const std::vector<std::string>& args);
// Collects the output of a started command until it exits (with what was
// already read).
CliResult finish_cli(CliProcess& p);
// Reads a started command's output until its stderr holds `needle` at or
// after offset `from`: true then; false when the command closed its output
// or `seconds` passed first. For a test to wait on what a command says it
// did, not on how long that takes.
bool wait_for_stderr(CliProcess& p, const std::string& needle, double seconds, std::size_t from = 0);
// Reads what a started command has written so far, without waiting.
void drain_output(CliProcess& p);

}  // namespace telenano::test
