// The paper's experiments by name (experiment::run_named: the same summary
// as `telenano experiment NAME --json`) and their configurations.
#include <stdlib.h>

#include <cmath>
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

namespace {

std::string toml_value(const py::handle& v, const std::string& where) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) {
    const double x = v.cast<double>();
    if (!std::isfinite(x)) throw InvalidParameter(where, x, "must be a finite number");
    return py::repr(v).cast<std::string>();  // shortest round-trip form
  }
  if (py::isinstance<py::str>(v)) return nlohmann::json(v.cast<std::string>()).dump();  // a TOML basic string
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string s = "[";
    bool first = true;
    for (const py::handle& e : v) {
      if (!first) s += ", ";
      first = false;
      s += toml_value(e, where);
    }
    return s + "]";
  }
  throw InvalidParameter(where, py::repr(v).cast<std::string>(), "must be a bool, int, float, str or a list of them");
}

void toml_table(const py::dict& d, const std::string& prefix, std::string& out) {
  // Keys first, then the sub-tables (TOML puts a table's keys before its sub-tables).
  std::string tables;
  std::string keys;
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k).cast<std::string>();
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (py::isinstance<py::dict>(v)) {
      std::string sub;
      toml_table(v.cast<py::dict>(), name, sub);
      tables += sub;
    } else {
      keys += nlohmann::json(key).dump() + " = " + toml_value(v, "config." + name) + "\n";
    }
  }
  if (!prefix.empty() && !keys.empty()) out += "[" + prefix + "]\n";
  out += keys;
  out += tables;
}

}  // namespace

std::string toml_text(const py::dict& config) {
  std::string out;
  toml_table(config, "", out);
  return out;
}

experiment::ExperimentConfig config_for(std::string_view name, const py::object& config) {
  const experiment::ExperimentConfig base = experiment::default_config(name);
  if (config.is_none()) return base;
  if (py::isinstance<py::dict>(config))
    return experiment::parse_config(toml_text(config.cast<py::dict>()), "config (dict)", base);
  if (py::isinstance<py::str>(config) || py::hasattr(config, "__fspath__"))
    return experiment::load_config(config.cast<std::filesystem::path>(), base);
  throw InvalidParameter("config", py::repr(config).cast<std::string>(),
                         "must be None, a TOML file's path or a dict of TOML sections");
}

// A fresh directory under the system's temporary directory.
std::filesystem::path fresh_directory() {
  std::string t = (std::filesystem::temp_directory_path() / "telenano-XXXXXX").string();
  if (mkdtemp(t.data()) == nullptr) throw FileError(t, "cannot create a temporary directory");
  return t;
}

void bind_experiment(py::module_& m) {
  m.def("experiment_names", &experiment::experiment_names, "The experiments run_experiment knows, in order.");
  m.def(
      "run_experiment",
      [](const std::string& name, const py::object& config, std::optional<std::filesystem::path> out,
         py::object progress) {
        // Unknown names before any directory is made.
        const experiment::ExperimentConfig c = config_for(name, config);
        const std::filesystem::path dir = out ? *out : fresh_directory();
        nlohmann::json summary;
        {
          // Declared before the release: destroyed after the GIL is back.
          const experiment::Progress report = python_progress(std::move(progress));
          py::gil_scoped_release release;
          summary = experiment::run_named(name, c, dir, report).summary;
        }
        return to_python(summary);
      },
      py::arg("name"), py::arg("config") = py::none(), py::arg("out") = py::none(), py::kw_only(),
      py::arg("progress") = py::none(),
      "Runs the experiment `name` (experiment_names()) and returns its summary.json as a dict (the summary of "
      "`telenano experiment NAME --json`, \"out\" included). The files (summary.json, trace.csv, session.tnrec...) "
      "go into `out`; with out=None into a fresh temporary directory, kept, whose path is the summary's \"out\". "
      "`config`: a TOML file's path or a dict of TOML sections ({\"control\": {\"alpha_f\": 4e6}}) over the "
      "experiment's defaults; `progress`: called with the fraction done. Releases the GIL; loop-times runs without "
      "its graphics row.");
}

}  // namespace telenano::python
