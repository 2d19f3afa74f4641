// Scans: reading any supported file or synthetic spec, the channels as
// read-only numpy views, processing (each returns a new channel) and the
// .gsf / .gwy writers. All of it calls telenano::surface.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "telenano/surface/load_surface.hpp"
#include "telenano/surface/processing.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "telenano/surface/write_gwy.hpp"

namespace telenano::python {

py::array channel_array(const Channel& c, py::handle owner) {
  const surface::HeightMap& m = *c.map;
  const auto rows = static_cast<py::ssize_t>(m.yres), cols = static_cast<py::ssize_t>(m.xres);
  const auto item = static_cast<py::ssize_t>(sizeof(surface::Sample));
  // HeightMap stores rows top first, row-major: numpy's C order as it is.
  py::array_t<float> a({rows, cols}, {cols * item, item}, m.data.data(), owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

namespace {

// A new channel owning `map`.
Channel own(surface::HeightMap map) { return Channel{std::make_shared<const surface::HeightMap>(std::move(map))}; }

surface::LineMethod line_method(const std::string& name) {
  if (name == "median") return surface::LineMethod::kMedian;
  if (name == "mean") return surface::LineMethod::kMean;
  throw InvalidParameter("method", name, "must be 'median' or 'mean'");
}

surface::Interpolation interpolation(const std::string& name) {
  if (name == "bicubic") return surface::Interpolation::kBicubic;
  if (name == "bilinear") return surface::Interpolation::kBilinear;
  throw InvalidParameter("interpolation", name, "must be 'bicubic' or 'bilinear'");
}

Channel channel_from_array(const py::array_t<double, py::array::c_style | py::array::forcecast>& data, double xreal,
                           double yreal, const std::string& title, const std::string& z_unit,
                           const std::string& xy_unit, int id) {
  if (data.ndim() != 2) throw InvalidParameter("data", static_cast<double>(data.ndim()), "must be a 2-D array");
  surface::HeightMap m;
  m.id = id;
  m.title = title;
  m.yres = static_cast<std::size_t>(data.shape(0));
  m.xres = static_cast<std::size_t>(data.shape(1));
  m.xreal = xreal;
  m.yreal = yreal;
  m.xy_unit = xy_unit;
  m.z_unit = z_unit;
  if (m.xres * m.yres > surface::kMaxPixels)
    throw InvalidParameter("data", static_cast<double>(m.xres * m.yres), "has more pixels than 2^28");
  m.data.resize(m.xres * m.yres);
  const double* p = data.data();
  for (std::size_t i = 0; i < m.data.size(); ++i) {
    if (!std::isfinite(p[i])) throw InvalidParameter("data", p[i], "must hold finite heights (no NaN or inf)");
    m.data[i] = static_cast<surface::Sample>(p[i]);
  }
  m.validate("data");
  return own(std::move(m));
}

std::vector<surface::HeightMap> maps_of(const std::vector<Channel>& channels) {
  std::vector<surface::HeightMap> maps;
  maps.reserve(channels.size());
  for (const Channel& c : channels) maps.push_back(*c.map);
  return maps;
}

Channel channel_at(const Scan& s, py::ssize_t i) {
  const auto n = static_cast<py::ssize_t>(s.file->channels.size());
  if (i < 0) i += n;
  if (i < 0 || i >= n) throw py::index_error("channel index out of range");
  // Aliasing: the channel shares the scan's ownership.
  return Channel{std::shared_ptr<const surface::HeightMap>(s.file, &s.file->channels[static_cast<std::size_t>(i)])};
}

}  // namespace

void bind_scan(py::module_& m) {
  py::class_<Channel>(m, "Channel",
                      "One channel of a scan (topography, phase, current...): an immutable height map in frame S "
                      "(docs/notation.md). Processing returns a new Channel.")
      .def(py::init(&channel_from_array), py::arg("data"), py::arg("xreal"), py::arg("yreal"),
           py::arg("title") = "Height", py::arg("z_unit") = "m", py::arg("xy_unit") = "m", py::arg("id") = 0,
           "A channel from a 2-D array (row 0 the top row), copied to float32; xreal, yreal [xy_unit].")
      .def_property_readonly("id", [](const Channel& c) { return c.map->id; })
      .def_property_readonly("title", [](const Channel& c) { return c.map->title; })
      .def_property_readonly("xres", [](const Channel& c) { return c.map->xres; })
      .def_property_readonly("yres", [](const Channel& c) { return c.map->yres; })
      .def_property_readonly("xreal", [](const Channel& c) { return c.map->xreal; })
      .def_property_readonly("yreal", [](const Channel& c) { return c.map->yreal; })
      .def_property_readonly("xoff", [](const Channel& c) { return c.map->xoff; })
      .def_property_readonly("yoff", [](const Channel& c) { return c.map->yoff; })
      .def_property_readonly("dx", [](const Channel& c) { return c.map->dx(); })
      .def_property_readonly("dy", [](const Channel& c) { return c.map->dy(); })
      .def_property_readonly("xy_unit", [](const Channel& c) { return c.map->xy_unit; })
      .def_property_readonly("z_unit", [](const Channel& c) { return c.map->z_unit; })
      .def_property_readonly(
          "metadata",
          [](const Channel& c) {
            py::dict d;
            for (const auto& [k, v] : c.map->metadata) d[py::str(k)] = py::str(v);
            return d;
          },
          "The file's metadata as a dict of strings (a copy).")
      .def_property_readonly(
          "data", [](py::object self) { return channel_array(self.cast<const Channel&>(), self); },
          "Read-only float32 array (yres, xres) sharing the channel's memory; row 0 is the top row.")
      .def_property_readonly("shape", [](const Channel& c) { return py::make_tuple(c.map->yres, c.map->xres); })
      .def(
          "z_range", [](const Channel& c) { return c.map->z_range(); }, "(min, max) of the finite values [z_unit].")
      .def(
          "fit_plane",
          [](const Channel& c) {
            const surface::Plane p = surface::fit_plane(*c.map);
            return py::make_tuple(p.a, p.bx, p.by);
          },
          "The least-squares plane z = a + bx x + by y as (a, bx, by).")
      .def(
          "level_plane",
          [](const Channel& c) {
            surface::HeightMap copy = *c.map;
            surface::level_plane(copy);
            return own(std::move(copy));
          },
          "A copy with the fitted plane subtracted (Gwyddion's plane level).")
      .def(
          "flatten_lines",
          [](const Channel& c, const std::string& method) {
            surface::HeightMap copy = *c.map;
            surface::flatten_lines(copy, line_method(method));
            return own(std::move(copy));
          },
          py::arg("method") = "median", "A copy with each row's median (or mean) subtracted (align rows).")
      .def(
          "crop",
          [](const Channel& c, std::size_t col, std::size_t row, std::size_t width, std::size_t height) {
            return own(surface::crop(*c.map, col, row, width, height));
          },
          py::arg("col"), py::arg("row"), py::arg("width"), py::arg("height"),
          "The width x height sub-map whose top-left pixel is (row, col).")
      .def(
          "resample",
          [](const Channel& c, std::size_t xres, std::size_t yres, const std::string& how) {
            return own(surface::resample(*c.map, xres, yres, interpolation(how)));
          },
          py::arg("xres"), py::arg("yres"), py::arg("interpolation") = "bicubic",
          "The map on a new xres x yres grid over the same area.")
      .def("__repr__", [](const Channel& c) {
        return "<telenano.Channel " + std::to_string(c.map->id) + " '" + c.map->title + "' " +
               std::to_string(c.map->xres) + "x" + std::to_string(c.map->yres) + " [" + c.map->z_unit + "]>";
      });

  py::class_<Scan>(m, "Scan", "A scan file's channels in file order, as read_scan returns them.")
      .def(py::init([](const std::vector<Channel>& channels, const std::string& format) {
             if (channels.empty()) throw InvalidParameter("channels", "(none)", "must hold at least one channel");
             auto f = std::make_shared<surface::SurfaceFile>();
             f->format = format;
             f->channels = maps_of(channels);
             return Scan{std::move(f)};
           }),
           py::arg("channels"), py::arg("format") = "python", "A scan of these channels (copied).")
      .def_property_readonly(
          "format", [](const Scan& s) { return s.file->format; },
          "The format read: gwy, gsf, nanoscope, sxm, ascii, png, gwyddion or synthetic.")
      .def_property_readonly("channels",
                             [](const Scan& s) {
                               std::vector<Channel> v;
                               for (std::size_t i = 0; i < s.file->channels.size(); ++i)
                                 v.push_back(channel_at(s, static_cast<py::ssize_t>(i)));
                               return v;
                             })
      .def(
          "channel",
          [](const Scan& s, int id) {
            const surface::HeightMap& c = s.file->channel(id);
            return Channel{std::shared_ptr<const surface::HeightMap>(s.file, &c)};
          },
          py::arg("id"), "The channel with this id (ValueError when absent).")
      .def("__len__", [](const Scan& s) { return s.file->channels.size(); })
      .def("__getitem__", &channel_at)
      .def("__repr__", [](const Scan& s) {
        return "<telenano.Scan " + s.file->format + ", " + std::to_string(s.file->channels.size()) + " channel(s)>";
      });

  m.def(
      "read_scan",
      [](const py::object& path) {
        const std::string spec =
            py::isinstance<py::str>(path) ? path.cast<std::string>() : path.cast<std::filesystem::path>().string();
        std::shared_ptr<surface::SurfaceFile> f;
        {
          py::gil_scoped_release release;
          f = std::make_shared<surface::SurfaceFile>(surface::load_surface(spec));
        }
        return Scan{std::move(f)};
      },
      py::arg("path"),
      "Reads a scan file in any supported format (detected by content: gwy, gsf, NanoScope, sxm, ASCII, PNG, or "
      "through Gwyddion) or generates `synthetic:NAME[,key=value]`. Channel.data: float32 heights [z_unit, m for "
      "topography] over xreal x yreal [m]. "
      "OSError when unreadable, telenano.FormatError when damaged, ValueError for bad options.");
  m.def(
      "_time_read_scan",
      [](const std::string& spec, int repeats) {
        // The C++ side of python/bench/read_scan_bench.py: the read that
        // read_scan makes, timed in C++ without Python in the loop [s].
        std::vector<double> t;
        py::gil_scoped_release release;
        for (int i = 0; i < repeats; ++i) {
          const auto t0 = std::chrono::steady_clock::now();
          const surface::SurfaceFile f = surface::load_surface(spec);
          t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        return t;
      },
      py::arg("spec"), py::arg("repeats") = 1, "Benchmark helper: seconds of each C++ load_surface(spec).");
  m.def(
      "write_gsf",
      [](const std::filesystem::path& path, const Channel& c) {
        py::gil_scoped_release release;
        surface::write_gsf_file(path, *c.map);
      },
      py::arg("path"), py::arg("data"), "Writes a Channel as a Gwyddion Simple Field (.gsf).");
  m.def(
      "write_gsf",
      [](const std::filesystem::path& path, const py::array_t<double, py::array::c_style | py::array::forcecast>& data,
         double xreal, double yreal, const std::string& title, const std::string& z_unit) {
        const Channel c = channel_from_array(data, xreal, yreal, title, z_unit, "m", 0);
        py::gil_scoped_release release;
        surface::write_gsf_file(path, *c.map);
      },
      py::arg("path"), py::arg("data"), py::arg("xreal"), py::arg("yreal"), py::arg("title") = "",
      py::arg("z_unit") = "m",
      "Writes a 2-D array of heights [z_unit] (row 0 the top row, any float dtype, stored as float32) over "
      "xreal x yreal [m] as a Gwyddion Simple Field (.gsf). ValueError for NaN or inf samples, OSError when the file "
      "cannot be written.");
  m.def(
      "level",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& data, const std::string& method) {
        if (method != "plane" && method != "lines")
          throw InvalidParameter("method", method, "must be 'plane' or 'lines'");
        if (data.ndim() != 2) throw InvalidParameter("data", static_cast<double>(data.ndim()), "must be a 2-D array");
        // One unit per pixel: the levelled heights do not depend on the pixel size.
        const Channel c = channel_from_array(data, static_cast<double>(data.shape(1)),
                                             static_cast<double>(data.shape(0)), "", "m", "m", 0);
        surface::HeightMap map = *c.map;
        {
          py::gil_scoped_release release;
          if (method == "plane")
            surface::level_plane(map);
          else
            surface::flatten_lines(map, surface::LineMethod::kMedian);
        }
        py::array_t<float> out({static_cast<py::ssize_t>(map.yres), static_cast<py::ssize_t>(map.xres)});
        std::copy(map.data.begin(), map.data.end(), out.mutable_data());
        return out;
      },
      py::arg("data"), py::arg("method") = "plane",
      "A levelled copy (float32) of a 2-D array of heights: 'plane' subtracts the least-squares plane "
      "(Gwyddion's plane level), 'lines' each row's median (align rows). ValueError for another method or NaN.");
  m.def(
      "write_gwy",
      [](const std::filesystem::path& path, py::object channels) {
        std::vector<surface::HeightMap> maps;
        if (py::isinstance<Scan>(channels))
          maps = channels.cast<const Scan&>().file->channels;
        else if (py::isinstance<Channel>(channels))
          maps.push_back(*channels.cast<const Channel&>().map);
        else
          maps = maps_of(channels.cast<std::vector<Channel>>());
        py::gil_scoped_release release;
        surface::write_gwy_file(path, maps);
      },
      py::arg("path"), py::arg("channels"),
      "Writes a Scan, a Channel or a list of channels as a Gwyddion native file (.gwy).");
}

}  // namespace telenano::python
