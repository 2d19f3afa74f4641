// Long runs called from Python: a progress function that takes the GIL to
// honour Ctrl-C (KeyboardInterrupt ends the run) and to call an optional
// Python callback; and the experiment configuration a call names.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "bindings.hpp"
#include "telenano/experiment/config.hpp"
#include "telenano/experiment/touch.hpp"

namespace telenano::python {

// Must be destroyed with the GIL held (it holds `callback`).
experiment::Progress python_progress(py::object callback);

// The experiment's defaults (experiment::default_config), with `config` over
// them: None, a TOML file's path, or a dict of TOML sections (serialised to
// TOML text and parsed by experiment::parse_config). Needs the GIL.
experiment::ExperimentConfig config_for(std::string_view name, const py::object& config);

// A dict of TOML sections {"control": {"alpha_f": 4e6}, ...} as TOML text.
std::string toml_text(const py::dict& config);

}  // namespace telenano::python
