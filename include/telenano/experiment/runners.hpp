// The paper's experiments as something to run with progress and cancel:
// touch-z (Fig. 8), touch-xy (Fig. 9) and deform-sequence (Fig. 10), each a
// name, a line of description and a function whose outcome is plain data
// (summary values in SI with their unit, the files written, the figure to
// show and, for the touches, the recorded session and the stack to replay it
// on). The GUI's Experiments panel runs them; this module knows nothing of
// the GUI, which is handed this list by the app (GuiOptions::experiments).
//
// loop-times is not offered: it times the real-time loop and the graphics,
// which a GUI running its own session beside it would disturb.
#pragma once

#include <atomic>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::experiment {

// One summary value, kept in SI so that it can be compared with a headless
// run (the GUI shows it with an SI prefix: -8.07e-8 N as "-80.7 nN").
struct Quantity {
  std::string name;    // "pull-off", "jump-in separation", ...
  double value = 0.0;  // [unit]
  std::string unit;    // SI unit: "N", "m"; "" for a count
};

// What a finished run gives its caller.
struct RunOutcome {
  std::vector<Quantity> summary;
  std::vector<std::filesystem::path> files;  // what the run wrote
  std::filesystem::path figure;              // the PNG to show (force.png); "" for none
  std::filesystem::path session;             // the recorded session (session.tnrec); "" when not recorded
  runtime::StackConfig stack;                // the stack the run used: with device "replay" over `session`
                                             // the slave repeats the run bit for bit
};

// Runs one experiment. `config`: a TOML file, empty for the built-in paper
// defaults; `out`: the folder for its files. Reports progress in [0, 1]; a
// caller that cancels makes its progress function throw RunCancelled, so a
// run that reports progress stops at its next report (`cancel` is there for
// a run to check between steps of its own). Throws Error for a bad
// configuration or an unwritable folder.
using RunFunction =
    std::function<RunOutcome(const std::filesystem::path& config, const std::filesystem::path& out,
                             const std::function<void(double)>& progress, const std::atomic<bool>& cancel)>;

struct Runner {
  std::string name;         // "touch-z" (as `telenano experiment NAME`)
  std::string description;  // one line for a list
  RunFunction run;
};

// Thrown out of a run by its caller's progress function once it is cancelled.
struct RunCancelled : std::exception {
  const char* what() const noexcept override { return "experiment cancelled"; }
};

// touch-z, touch-xy, deform-sequence, push-particle, push-rod, in that order. Each reads its config
// file (empty: paper_config()) on the calling thread and throws what
// load_config and the run throw; deform-sequence renders on a headless
// context of its own.
std::vector<Runner> runners();

}  // namespace telenano::experiment
