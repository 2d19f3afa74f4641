// The telenano._telenano extension module: the library's exceptions as
// Python's, then each area's functions and classes.
#include <exception>

#include "bindings.hpp"

namespace telenano::python {

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value());
      return d;
    }
    default: return py::none();
  }
}

py::dict columns_dict(const py::array_t<double>& table, const std::vector<std::string>& names) {
  py::dict d;
  py::object t = table;
  for (std::size_t k = 0; k < names.size(); ++k) d[py::str(names[k])] = t[py::make_tuple(py::ellipsis(), k)];
  return d;
}

}  // namespace telenano::python

PYBIND11_MODULE(_telenano, m) {
  using namespace telenano;
  namespace py = pybind11;
  m.doc() =
      "telenano's C++ library: AFM scans, contact mechanics, the cantilever, the experiments, recordings, "
      "the simulated AFM and scripted teleoperation runs (docs/python.md)";
  m.attr("__version__") = TELENANO_VERSION;  // the project's version (CMakeLists.txt)
  // A damaged file or a file in another format: a ValueError (the content
  // is wrong), not an OSError. One reference kept for the process's life.
  static PyObject* format_error = PyErr_NewExceptionWithDoc(
      "telenano.FormatError", "A file whose content is damaged or not in the expected format (telenano::FormatError).",
      PyExc_ValueError, nullptr);
  if (format_error == nullptr) throw py::error_already_set();
  m.add_object("FormatError", py::handle(format_error).inc_ref());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FormatError& e) {
      PyErr_SetString(format_error, e.what());
    } catch (const FileError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const InvalidParameter& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  python::bind_scan(m);
  python::bind_contact(m);
  python::bind_cantilever(m);
  python::bind_experiment(m);
  python::bind_recording(m);
  python::bind_afm(m);
  python::bind_run(m);
  python::bind_imaging(m);
}
