// The paper's experiments by name (experiment::run_named: the same summary
// as `telenano experiment NAME --json`) and their configurations.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "progress.hpp"
#include "telenano/experiment/config.hpp"
#include "telenano/experiment/named_run.hpp"

namespace telenano::python {

experiment::Progress python_progress(py::object callback) {
  // Called with the GIL released: take it to look for Ctrl-C and to call back.
  // Shared, so that the library's copies of the function never touch the
  // object's reference count without the GIL.
  auto cb = std::make_shared<py::object>(std::move(callback));
  return [cb](double fraction) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!cb->is_none()) (*cb)(fraction);
  };
}

experiment::ExperimentConfig config_for(std::string_view name, const std::optional<std::filesystem::path>& config) {
  const experiment::ExperimentConfig base = experiment::default_config(name);
  return config ? experiment::load_config(*config, base) : base;
}

void bind_experiment(py::module_& m) {
  m.def("experiment_names", &experiment::experiment_names, "The experiments run_experiment knows, in order.");
  m.def(
      "run_experiment",
      [](const std::string& name, const std::filesystem::path& out, std::optional<std::filesystem::path> config,
         py::object progress) {
        nlohmann::json summary;
        {
          // Declared before the release: destroyed after the GIL is back.
          const experiment::Progress report = python_progress(std::move(progress));
          py::gil_scoped_release release;
          summary = experiment::run_named(name, config_for(name, config), out, report).summary;
        }
        return to_python(summary);
      },
      py::arg("name"), py::arg("out"), py::kw_only(), py::arg("config") = py::none(), py::arg("progress") = py::none(),
      "Runs the experiment `name` (experiment_names()) writing its files into `out`; returns the summary of "
      "`telenano experiment NAME --json` (\"out\" included). `config`: a TOML file over the experiment's defaults; "
      "`progress`: called with the fraction done. loop-times runs without its graphics row.");
}

}  // namespace telenano::python
