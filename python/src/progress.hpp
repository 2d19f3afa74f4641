// Long runs called from Python: a progress function that takes the GIL to
// honour Ctrl-C (KeyboardInterrupt ends the run) and to call an optional
// Python callback; and the experiment configuration a call names.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include "bindings.hpp"
#include "telenano/experiment/config.hpp"
#include "telenano/experiment/touch.hpp"

namespace telenano::python {

// Must be destroyed with the GIL held (it holds `callback`).
experiment::Progress python_progress(py::object callback);

// The experiment's defaults (experiment::default_config), with `config`'s TOML over them.
experiment::ExperimentConfig config_for(std::string_view name, const std::optional<std::filesystem::path>& config);

}  // namespace telenano::python
