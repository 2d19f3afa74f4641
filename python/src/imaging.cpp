// Imaging and objects: the particle detection of `telenano objects detect`,
// the blind tip estimation of `telenano tip estimate` and the simulated
// AFM's raster scan of `telenano scan`, through the library calls those
// commands make; the dicts carry their --json keys.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "bindings.hpp"
#include "progress.hpp"
#include "telenano/experiment/config.hpp"
#include "telenano/imaging/blind_tip.hpp"
#include "telenano/imaging/tip_shape.hpp"
#include "telenano/imaging/world_image.hpp"
#include "telenano/objects/detect.hpp"
#include "telenano/objects/detect_report.hpp"
#include "telenano/objects/scene_file.hpp"
#include "telenano/slave/raster_scan.hpp"
#include "telenano/surface/load_surface.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "telenano/surface/write_gwy.hpp"
#include "telenano/viewer/surface_source.hpp"

namespace telenano::python {

namespace {

// A scan argument: a read_scan spec (its channel `channel`, default the
// first, as the CLI loads it) or a Channel.
surface::HeightMap map_of(const py::object& scan, std::optional<int> channel) {
  if (py::isinstance<Channel>(scan)) {
    if (channel) throw InvalidParameter("channel", *channel, "applies to a file or spec only, not a Channel");
    return *scan.cast<const Channel&>().map;
  }
  const std::string spec =
      py::isinstance<py::str>(scan) ? scan.cast<std::string>() : scan.cast<std::filesystem::path>().string();
  py::gil_scoped_release release;
  return viewer::load_display_surface(spec, channel.value_or(-1));
}

std::string name_of(const py::object& scan) {
  if (py::isinstance<Channel>(scan)) return "channel '" + scan.cast<const Channel&>().map->title + "'";
  return py::str(scan).cast<std::string>();
}

Channel own(surface::HeightMap map) { return Channel{std::make_shared<const surface::HeightMap>(std::move(map))}; }

void write_map(const std::filesystem::path& out, const surface::HeightMap& map) {
  const std::string ext = out.extension().string();
  if (ext == ".gsf")
    surface::write_gsf_file(out, map);
  else if (ext == ".gwy")
    surface::write_gwy_file(out, std::span<const surface::HeightMap>(&map, 1));
  else
    throw InvalidParameter("out", out.string(), "must end in .gsf or .gwy");
}

const char* const kChannelFileNames[slave::kScanChannels] = {
    "", "height-retrace", "error-trace", "error-retrace", "zsensor-trace", "zsensor-retrace"};

}  // namespace

void bind_imaging(py::module_& m) {
  m.def(
      "detect_objects",
      [](const py::object& scan, std::optional<int> channel, const std::string& level,
         std::optional<double> min_height) {
        if (min_height && !(std::isfinite(*min_height) && *min_height > 0.0))
          throw InvalidParameter("min_height", *min_height, "must be finite and > 0 [m]");
        objects::DetectOptions opts;
        opts.levelling =
            with_arg_names({{"--level", "level"}}, [&] { return objects::detect_levelling_by_name(level); });
        opts.min_height = min_height.value_or(0.0);
        surface::HeightMap map = map_of(scan, channel);
        const std::string where = name_of(scan);
        objects::Detection d;
        {
          py::gil_scoped_release release;
          d = objects::detect_particles(std::move(map), opts, where);
        }
        return to_python(objects::detection_report(d));
      },
      py::arg("scan"), py::kw_only(), py::arg("channel") = py::none(), py::arg("level") = "plane",
      py::arg("min_height") = py::none(),
      "The particles of a scan (a read_scan spec or a Channel): levelling ('plane', 'lines' or 'none'), threshold "
      "and watershed, apex and height, as `telenano objects detect --json`: {count, objects: [{id, type, x, y "
      "(apex in S [m]), radius, height, base_z, width [m]}]}. min_height [m]: grains lower are ignored (default: "
      "6 noise sigmas). Releases the GIL.");

  m.def(
      "estimate_tip",
      [](const py::object& scan, std::optional<int> channel, std::size_t tip_px, std::optional<double> threshold,
         std::optional<std::filesystem::path> out) {
        if (out) {
          const std::string ext = out->extension().string();
          if (ext != ".gsf" && ext != ".gwy") throw InvalidParameter("out", out->string(), "must end in .gsf or .gwy");
        }
        if (threshold && !std::isfinite(*threshold))
          throw InvalidParameter("threshold", *threshold, "must be finite [m]");
        const surface::HeightMap image = map_of(scan, channel);
        const std::string where = name_of(scan);
        imaging::BlindTip est;
        imaging::TipApex apex;
        double t = 0.0;
        {
          py::gil_scoped_release release;
          // 4 x the image's noise unless given, as `telenano tip estimate` (docs/imaging.md).
          t = threshold ? *threshold : 4.0 * imaging::image_noise(image, where);
          est = with_arg_names({{"blind_tip.tip_px", "tip_px"}, {"blind_tip.threshold", "threshold"}}, [&] {
            return imaging::estimate_tip(image, {tip_px, t, 50}, where);
          });
          apex = imaging::fit_tip_apex(est.tip, where);
          if (out) write_map(*out, est.tip);
        }
        py::dict d = to_python({{"out", out ? out->string() : std::string()},
                                {"tip_px", est.tip.xres},
                                {"apex_radius_m", apex.apex_radius},
                                {"half_angle_deg", apex.half_angle_deg},
                                {"threshold_m", t},
                                {"iterations", est.iterations},
                                {"converged", est.converged}});
        d["tip"] = own(std::move(est.tip));
        return d;
      },
      py::arg("scan"), py::kw_only(), py::arg("channel") = py::none(), py::arg("tip_px") = 21,
      py::arg("threshold") = py::none(), py::arg("out") = py::none(),
      "Blind tip estimation (Villarrubia) from a scan (a read_scan spec or a Channel), as `telenano tip estimate "
      "--json`: out, tip_px, apex_radius_m, half_angle_deg, threshold_m [m] (default 4 x the image's noise), "
      "iterations, converged; and `tip`, the estimated tip as a Channel (heights [m]). `out`: a .gsf or .gwy file "
      "for the tip. Releases the GIL.");

  m.def(
      "scan",
      [](const py::object& surface, std::optional<std::filesystem::path> out, std::optional<int> channel,
         std::optional<std::filesystem::path> objects_file, std::optional<std::array<double, 4>> window,
         const py::object& px, std::optional<std::filesystem::path> tip_file, double tip_radius, double tip_half_angle,
         const std::string& mode, double setpoint, double line_rate, double bandwidth, double proportional_gain,
         double sample_rate, double xy_bandwidth, bool open_loop, std::optional<std::array<double, 3>> drift,
         const py::object& config, std::uint64_t seed) {
        if (mode != "contact" && mode != "tapping") throw InvalidParameter("mode", mode, "is contact or tapping");
        if (out) {
          const std::string ext = out->extension().string();
          if (ext != ".gsf" && ext != ".gwy") throw InvalidParameter("out", out->string(), "must end in .gsf or .gwy");
        }
        std::size_t nx = 0, ny = 0;
        {
          std::vector<double> v;
          if (py::isinstance<py::int_>(px) || py::isinstance<py::float_>(px)) {
            v = {px.cast<double>(), px.cast<double>()};
          } else {
            v = px.cast<std::vector<double>>();
          }
          if (v.size() != 2) throw InvalidParameter("px", "(sequence)", "expects NX or (NX, NY) pixels");
          for (double n : v)
            if (!(n >= 2 && n <= 16384 && n == std::floor(n)))
              throw InvalidParameter("px", n, "needs 2 .. 16384 pixels");
          nx = static_cast<std::size_t>(v[0]);
          ny = static_cast<std::size_t>(v[1]);
        }
        // The instrument: the paper's, or the config's (as `telenano scan --config`).
        slave::SimulatedAfmParameters inst;
        if (config.is_none())
          inst = experiment::paper_config().stack.afm;
        else if (py::isinstance<py::dict>(config))
          inst = experiment::parse_config(toml_text(config.cast<py::dict>()), "config (dict)").stack.afm;
        else
          inst = experiment::load_config(config.cast<std::filesystem::path>()).stack.afm;
        if (drift)
          for (std::size_t a = 0; a < 3; ++a) inst.stage.axes[a].drift_rate = (*drift)[a];
        const surface::HeightMap substrate = map_of(surface, channel);
        const std::string where = name_of(surface);
        slave::ScanParameters p;
        p.mode = mode == "tapping" ? slave::ScanMode::kTapping : slave::ScanMode::kContact;
        p.setpoint = setpoint;
        p.line_rate = line_rate;
        p.feedback.bandwidth = bandwidth;
        p.feedback.proportional_gain = proportional_gain;
        p.feedback.sample_rate = sample_rate;
        p.lateral.closed_loop = !open_loop;
        p.lateral.bandwidth = xy_bandwidth;
        p.seed = seed;
        slave::ScanResult r;
        double wall = 0.0;
        // The library names the CLI's flags; the arguments here are named without the dashes.
        constexpr ArgName kScanNames[] = {
            {"--line-rate", "line_rate"}, {"--px", "px"}, {"--setpoint", "setpoint"}, {"--window", "window"}};
        with_arg_names(kScanNames, [&] {
          py::gil_scoped_release release;
          objects::Scene scene;
          if (objects_file) scene = objects::load_scene_on(*objects_file, substrate);
          imaging::ScanWindow w;
          if (window) w = {(*window)[0], (*window)[1], (*window)[2], (*window)[3]};
          w = imaging::resolve_window(w, substrate);
          imaging::TipSource tip;
          tip.model = {tip_radius, tip_half_angle};
          if (tip_file)
            tip.map =
                imaging::normalised_tip(surface::load_surface(tip_file->string()).channels.front(), tip_file->string());
          const auto t0 = std::chrono::steady_clock::now();
          const surface::HeightMap world = imaging::world_image(substrate, scene, w, nx, ny, tip);
          r = slave::raster_scan(world, inst, p);
          wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          // The channels' metadata, as `telenano scan` writes it.
          const std::vector<std::pair<std::string, std::string>> meta = {
              {"telenano:scan_surface", where},
              {"telenano:scan_objects", objects_file ? objects_file->string() : "none"},
              {"telenano:scan_window_m", fmt::format("{:.17g},{:.17g},{:.17g},{:.17g}", w.x0, w.y0, w.width, w.height)},
              {"telenano:scan_mode", mode},
              {"telenano:scan_xy", open_loop ? "open loop" : fmt::format("closed loop, {:g} Hz", xy_bandwidth)},
              {"telenano:scan_setpoint", p.mode == slave::ScanMode::kTapping
                                             ? fmt::format("{:.6g} m amplitude", r.setpoint)
                                             : fmt::format("{:.6g} m deflection", r.setpoint)},
              {"telenano:scan_line_rate_hz", fmt::format("{:g}", line_rate)},
              {"telenano:scan_loop_bandwidth_hz", fmt::format("{:g}", r.bandwidth)},
              {"telenano:scan_loop_sample_rate_hz", fmt::format("{:g}", r.sample_rate)},
              {"telenano:scan_tip",
               tip_file ? tip_file->string()
                        : fmt::format("sphere-capped cone, R {:g} m, half angle {:g} deg", tip_radius, tip_half_angle)},
              {"telenano:scan_drift_m_per_s",
               fmt::format("{:g},{:g},{:g}", inst.stage.axes[0].drift_rate, inst.stage.axes[1].drift_rate,
                           inst.stage.axes[2].drift_rate)},
              {"telenano:scan_seed", std::to_string(seed)},
              {"telenano:scan_seconds_simulated", fmt::format("{:.6g}", r.seconds_simulated)},
          };
          for (surface::HeightMap& c : r.channels) c.metadata.insert(c.metadata.end(), meta.begin(), meta.end());
          if (out) {
            if (out->extension() == ".gwy") {
              surface::write_gwy_file(*out, r.channels);
            } else {
              for (const surface::HeightMap& c : r.channels) {
                std::filesystem::path f = *out;
                if (c.id != slave::kHeightTrace)
                  f.replace_extension(std::string(".") + kChannelFileNames[c.id] + ".gsf");
                surface::write_gsf_file(f, c);
              }
            }
          }
        });
        nlohmann::json channels = nlohmann::json::array();
        for (const surface::HeightMap& c : r.channels) {
          std::string file;
          if (out) {
            std::filesystem::path f = *out;
            if (out->extension() == ".gsf" && c.id != slave::kHeightTrace)
              f.replace_extension(std::string(".") + kChannelFileNames[c.id] + ".gsf");
            file = f.string();
          }
          channels.push_back({{"id", c.id}, {"title", c.title}, {"unit", c.z_unit}, {"file", file}});
        }
        py::dict d = to_python({{"file", out ? out->string() : std::string()},
                                {"xres", nx},
                                {"yres", ny},
                                {"seconds_simulated", r.seconds_simulated},
                                {"seconds_wall", wall},
                                {"realtime_factor", r.seconds_simulated / wall},
                                {"channels", channels},
                                {"loop_bandwidth_hz", r.bandwidth},
                                {"loop_sample_rate_hz", r.sample_rate},
                                {"travel_clamps", r.travel_clamps}});
        auto file = std::make_shared<surface::SurfaceFile>();
        file->format = "telenano-scan";
        file->channels = std::move(r.channels);
        d["scan"] = Scan{std::move(file)};
        return d;
      },
      py::arg("surface"), py::arg("out") = py::none(), py::kw_only(), py::arg("channel") = py::none(),
      py::arg("objects") = py::none(), py::arg("window") = py::none(), py::arg("px") = 256, py::arg("tip") = py::none(),
      py::arg("tip_radius") = 10e-9, py::arg("tip_half_angle") = 20.0, py::arg("mode") = "contact",
      py::arg("setpoint") = 0.0, py::arg("line_rate") = 1.0, py::arg("bandwidth") = 0.0,
      py::arg("proportional_gain") = 0.2, py::arg("sample_rate") = 10e3, py::arg("xy_bandwidth") = 100.0,
      py::arg("open_loop") = false, py::arg("drift") = py::none(), py::arg("config") = py::none(), py::arg("seed") = 1,
      "Images `surface` (a read_scan spec or a Channel, [m]) with the simulated AFM's raster scan, as `telenano "
      "scan --json`: file, xres, yres, seconds_simulated, seconds_wall [s], realtime_factor, channels ([{id, title, "
      "unit, file}]), loop_bandwidth_hz, loop_sample_rate_hz, travel_clamps; and `scan`, the six channels as a Scan "
      "(height, error and z-sensor, trace and retrace). Options as the CLI's flags: objects (a scene TOML), window "
      "(x0, y0, width, height [m]), px (NX or (NX, NY)), tip (a tip file) or tip_radius [m] and tip_half_angle "
      "[deg], mode 'contact' or 'tapping', setpoint [m], line_rate [lines/s], bandwidth [Hz] (0: automatic), "
      "proportional_gain, sample_rate [Hz], xy_bandwidth [Hz], open_loop, drift (vx, vy, vz [m/s]), config (an "
      "experiment TOML or a dict of its sections), seed. `out`: a .gwy file, or a .gsf beside which the other "
      "channels go. Releases the GIL.");
}

}  // namespace telenano::python
