// Shared pieces of the Python bindings (docs/python.md): one bind_* function
// per area, the conversion of the library's JSON documents to Python
// objects, the argument names a library error is reported under, and the
// owners that keep a scan's samples alive behind a numpy array.
#pragma once

#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "telenano/core/error.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::python {

namespace py = pybind11;

void bind_scan(py::module_& m);
void bind_contact(py::module_& m);
void bind_cantilever(py::module_& m);
void bind_experiment(py::module_& m);
void bind_recording(py::module_& m);
void bind_afm(py::module_& m);
void bind_run(py::module_& m);
void bind_imaging(py::module_& m);

// A JSON document as Python objects: objects as dicts, arrays as lists.
py::object to_python(const nlohmann::json& j);

// Runs f; an InvalidParameter naming one of `names`' library parameters is
// rethrown under the Python argument's name (the first of the pair), as
// the CLI names its flags.
struct ArgName {
  std::string_view library;
  std::string_view python;
};
template <class F>
decltype(auto) with_arg_names(std::span<const ArgName> names, F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const InvalidParameter& e) {
    for (const ArgName& n : names)
      if (e.parameter() == n.library) throw e.renamed(n.python);
    throw;
  }
}
template <class F>
decltype(auto) with_arg_names(std::initializer_list<ArgName> names, F&& f) {
  return with_arg_names(std::span<const ArgName>(names.begin(), names.size()), std::forward<F>(f));
}

// A channel as Python sees it: an immutable height map shared with the scan
// it came from (an aliasing pointer into the scan's SurfaceFile), so that
// its numpy view keeps the whole scan alive.
struct Channel {
  std::shared_ptr<const surface::HeightMap> map;
};

// A scan: the file's channels, immutable once read.
struct Scan {
  std::shared_ptr<const surface::SurfaceFile> file;
};

// A channel's samples as a read-only float32 array (yres, xres), row 0 the
// top row, sharing the channel's memory; `owner` (the Python Channel) is the
// array's base and keeps it alive.
py::array channel_array(const Channel& channel, py::handle owner);

// A numpy (n, cols) float64 array of n rows; fill(row, span) writes each.
template <class Fill>
py::array_t<double> rows_array(std::size_t n, std::size_t cols, Fill&& fill) {
  py::array_t<double> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(cols)});
  double* p = a.mutable_data();
  for (std::size_t i = 0; i < n; ++i) fill(i, std::span<double>(p + i * cols, cols));
  return a;
}

// The columns of a (n, names.size()) array as a dict name -> 1-D array
// (views of `table`, which they keep alive).
py::dict columns_dict(const py::array_t<double>& table, const std::vector<std::string>& names);

}  // namespace telenano::python
