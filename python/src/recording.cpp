// Recorded sessions (docs/recording.md): reading one, its samples as the
// columns of `telenano export --csv` (runtime::sample_columns), its events,
// and the CSV and HDF5 exports.
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "telenano/runtime/recorder_export.hpp"
#include "telenano/runtime/recorder_reader.hpp"

namespace telenano::python {

namespace {

struct Recording {
  std::shared_ptr<const runtime::Recording> rec;
};

Recording open_recording(const std::filesystem::path& path) {
  std::shared_ptr<runtime::Recording> rec;
  {
    py::gil_scoped_release release;
    rec = std::make_shared<runtime::Recording>(runtime::read_recording(path));
  }
  return Recording{std::move(rec)};
}

std::vector<std::string> sample_column_names();

py::dict samples_dict(const runtime::Recording& rec) {
  const auto& samples = rec.samples;
  const std::size_t cols = runtime::sample_columns().size();
  const auto table = rows_array(samples.size(), cols,
                                [&](std::size_t i, std::span<double> row) { runtime::sample_values(samples[i], row); });
  return columns_dict(table, sample_column_names());
}

std::vector<std::string> sample_column_names() {
  std::vector<std::string> names;
  for (const runtime::SampleColumn& c : runtime::sample_columns()) names.push_back(c.name);
  return names;
}

}  // namespace

void bind_recording(py::module_& m) {
  py::class_<Recording>(m, "Recording",
                        "A session file read back (runtime::read_recording) with its header, events and exports; "
                        "immutable. read_recording(path) gives its samples alone.")
      .def(py::init(&open_recording), py::arg("path"),
           "Reads a session file (OSError when unreadable, telenano.FormatError when not a session).")
      .def_property_readonly("version", [](const Recording& r) { return r.rec->version; })
      .def_property_readonly(
          "sample_rate", [](const Recording& r) { return r.rec->sample_rate; }, "[Hz]")
      .def_property_readonly("created_unix_ns", [](const Recording& r) { return r.rec->created_unix_ns; })
      .def_property_readonly("description", [](const Recording& r) { return r.rec->description; })
      .def_property_readonly("blocks", [](const Recording& r) { return r.rec->blocks; })
      .def_property_readonly("file_bytes", [](const Recording& r) { return r.rec->file_bytes; })
      .def_property_readonly("tail_bytes_dropped", [](const Recording& r) { return r.rec->tail_bytes_dropped; })
      .def_property_readonly("tail_reason", [](const Recording& r) { return r.rec->tail_reason; })
      .def("__len__", [](const Recording& r) { return r.rec->samples.size(); })
      .def(
          "samples", [](const Recording& r) { return samples_dict(*r.rec); },
          "The samples as float64 arrays keyed by the samples CSV's column names (t, tick, p_DM_x, ..., "
          "control_status), as `telenano export --csv` writes them.")
      .def_static(
          "sample_units",
          [] {
            py::dict d;
            for (const runtime::SampleColumn& c : runtime::sample_columns()) d[py::str(c.name)] = c.unit;
            return d;
          },
          "Each sample column's unit (\"\" for counts and bit masks).")
      .def(
          "events",
          [](const Recording& r) {
            py::list l;
            for (const runtime::EventRecord& e : r.rec->events) {
              py::dict d;
              d["t"] = e.t;
              d["tick"] = e.tick;
              d["code"] = e.code;
              d["value"] = e.value;
              d["text"] = std::string(e.text, strnlen(e.text, sizeof(e.text)));
              l.append(d);
            }
            return l;
          },
          "The events as dicts t, tick, code, value, text (the events CSV's columns).")
      .def(
          "export_csv",
          [](const Recording& r, const std::filesystem::path& out) {
            py::gil_scoped_release release;
            return runtime::export_csv(*r.rec, out);
          },
          py::arg("out"),
          "Writes the samples CSV (and the events, objects, fixtures CSVs beside it); returns the "
          "events file's path.")
      .def(
          "export_hdf5",
          [](const Recording& r, const std::filesystem::path& out) {
            py::gil_scoped_release release;
            runtime::export_hdf5(*r.rec, out);
          },
          py::arg("out"), "Writes the HDF5 export (RuntimeError when built without HDF5).")
      .def("__repr__", [](const Recording& r) {
        return "<telenano.Recording v" + std::to_string(r.rec->version) + ", " + std::to_string(r.rec->samples.size()) +
               " samples, " + std::to_string(r.rec->events.size()) + " events>";
      });
  m.def(
      "read_recording", [](const std::filesystem::path& path) { return samples_dict(*open_recording(path).rec); },
      py::arg("path"),
      "Reads a session file's samples: a dict of float64 arrays keyed by the columns of `telenano export --csv` "
      "(t [s], tick, p_DM_x [m], ..., control_status). OSError when unreadable, telenano.FormatError when not a "
      "session. Recording(path) gives the header and the events too.");
}

}  // namespace telenano::python
