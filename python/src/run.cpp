// telenano.run: a trajectory of your own through the whole pipeline, ticked
// deterministically (experiment::run_scripted, as the experiments tick);
// the trace's columns are those of trace.csv (experiment::trace_columns).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "progress.hpp"
#include "telenano/experiment/scripted_run.hpp"
#include "telenano/experiment/trace.hpp"
#include "telenano/master/scripted_device.hpp"

namespace telenano::python {

namespace {

// Waypoints from rows t, x, y, z[, buttons] (frame D, SI) or from a CSV file.
std::vector<master::Waypoint> waypoints_of(const py::object& trajectory) {
  if (py::isinstance<py::str>(trajectory) || py::hasattr(trajectory, "__fspath__"))
    return master::Trajectory::from_csv(trajectory.cast<std::filesystem::path>()).waypoints();
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(trajectory);
  if (!a || a.ndim() != 2 || (a.shape(1) != 4 && a.shape(1) != 5))
    throw InvalidParameter("trajectory", "(array)", "must be rows of t, x, y, z[, buttons] or a CSV file");
  std::vector<master::Waypoint> w(static_cast<std::size_t>(a.shape(0)));
  const auto cols = static_cast<std::size_t>(a.shape(1));
  const double* p = a.data();
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double* r = p + i * cols;
    w[i].t = r[0];
    w[i].p_DM = Vec3(r[1], r[2], r[3]);
    if (cols == 5) {
      if (!(r[4] >= 0.0 && r[4] < 4294967296.0 && r[4] == static_cast<double>(static_cast<std::uint32_t>(r[4]))))
        throw InvalidParameter("trajectory buttons", r[4], "must be an integer bit mask");
      w[i].buttons = static_cast<std::uint32_t>(r[4]);
    }
  }
  // Trajectory's own checks (increasing finite times), named after the argument.
  return with_arg_names({{"waypoints", "trajectory"}}, [&] { return master::Trajectory(std::move(w)).waypoints(); });
}

}  // namespace

void bind_run(py::module_& m) {
  m.def(
      "run",
      [](const py::object& trajectory, const py::object& config, std::optional<std::string> surface,
         std::optional<std::filesystem::path> out, std::optional<double> rate_hz, std::optional<std::uint64_t> seed,
         std::optional<double> position_scale, std::optional<double> force_scale, std::optional<double> clearance,
         py::object progress) {
        std::vector<master::Waypoint> waypoints = waypoints_of(trajectory);
        std::vector<experiment::TraceRow> trace;
        runtime::StackConfig c = config_for("touch-z", config).stack;
        {
          const experiment::Progress report = python_progress(std::move(progress));
          py::gil_scoped_release release;
          if (surface) c.surface = *surface;
          if (rate_hz) c.session.rate_hz = *rate_hz;
          if (seed) c.afm.seed = *seed;
          if (position_scale) c.position_scale = *position_scale;
          if (force_scale) c.force_scale = *force_scale;
          if (clearance) c.start_clearance = *clearance;
          trace = with_arg_names({{"start_clearance", "clearance"}}, [&] {
            return experiment::run_scripted(std::move(c), std::move(waypoints), out.value_or(std::filesystem::path()),
                                            report);
          });
        }
        const std::vector<std::string>& names = experiment::trace_columns();
        const auto table = rows_array(trace.size(), names.size(), [&](std::size_t i, std::span<double> r) {
          experiment::trace_values(trace[i], false, r);
        });
        return columns_dict(table, names);
      },
      py::arg("trajectory"), py::arg("config") = py::none(), py::kw_only(), py::arg("surface") = py::none(),
      py::arg("out") = py::none(), py::arg("rate_hz") = py::none(), py::arg("seed") = py::none(),
      py::arg("position_scale") = py::none(), py::arg("force_scale") = py::none(), py::arg("clearance") = py::none(),
      py::arg("progress") = py::none(),
      "Runs the pipeline (scripted hand -> bilateral controller -> simulated AFM -> force -> hand) along "
      "`trajectory` (rows t [s], x, y, z [m] in the device frame D, optional buttons; or a CSV file "
      "t,x,y,z[,buttons]), "
      "deterministically, tick by tick. Returns trace.csv's columns as arrays (t_s, master_*_m, slave_*_m, "
      "deflection_m, fx_N.., hand_f*_N, gap_m, base_height_m, contact, fed_f*_N). `config`: an experiment TOML file or "
      "a dict "
      "of its sections (configs/paper.toml's keys); releases the GIL; `out`: a folder for session.tnrec and "
      "trace.csv.");
}

}  // namespace telenano::python
