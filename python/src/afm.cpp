// The simulated AFM (slave::SimulatedAfm) on a channel: command the fine
// stage's setpoint, step, read the sensors and the simulation's truth. The
// instrument is the one an experiment configuration builds
// (runtime::stack_afm_parameters), the coarse stage over the channel's
// highest pixel unless told where.
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "progress.hpp"
#include "telenano/runtime/teleop_stack.hpp"
#include "telenano/slave/simulated_afm.hpp"

namespace telenano::python {

namespace {

struct Afm {
  Channel surface;  // the slave keeps a pointer to it
  std::unique_ptr<slave::SimulatedAfm> afm;
  Vec3 start = Vec3::Zero();
};

py::tuple vec(const Vec3& v) { return py::make_tuple(v.x(), v.y(), v.z()); }

py::dict reading_dict(const slave::SlaveReading& r) {
  py::dict d;
  d["t"] = r.t;
  d["sequence"] = r.sequence;
  d["p_ST"] = vec(r.p_ST);
  d["v_ST"] = vec(r.v_ST);
  d["bridge_voltage"] = r.bridge_voltage;
  d["lateral_voltage"] = r.lateral_voltage;
  d["deflection"] = r.deflection;
  d["lateral_deflection"] = r.lateral_deflection;
  d["f_T_S"] = vec(r.f_T_S);
  d["in_contact"] = r.in_contact;
  return d;
}

Vec3 vec3_of(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

// Columns of Afm.follow's result.
const std::vector<std::string> kFollowColumns{"t",       "p_ST_x",  "p_ST_y",     "p_ST_z",  "f_T_S_x",
                                              "f_T_S_y", "f_T_S_z", "deflection", "contact", "gap"};

}  // namespace

void bind_afm(py::module_& m) {
  py::class_<Afm>(m, "SimulatedAfm",
                  "The simulated AFM (cantilever, MD contact, piezo stage, bridge sensor) over a surface in metres, "
                  "stepped by hand for scripted experiments without the real-time loop.")
      .def(py::init([](const py::object& surface, const py::object& config, std::uint64_t seed,
                       std::optional<std::array<double, 3>> start, std::optional<double> clearance) {
             runtime::StackConfig c = config_for("touch-z", config).stack;
             c.afm.seed = seed;
             if (clearance) c.start_clearance = *clearance;
             if (start) {
               c.start = runtime::StartPoint::kGiven;
               c.start_xyz = vec3_of(*start);
             }
             Channel map;
             if (py::isinstance<Channel>(surface)) {
               map = surface.cast<Channel>();
             } else {
               c.surface = surface.cast<std::string>();
               map.map = std::make_shared<const surface::HeightMap>(
                   with_arg_names({{"start_clearance", "clearance"}}, [&] { return runtime::load_stack_scan(c); }));
             }
             Afm a{map, nullptr, Vec3::Zero()};
             with_arg_names({{"start_clearance", "clearance"}}, [&] {
               a.start = runtime::stack_start(c, *map.map);
               a.afm = std::make_unique<slave::SimulatedAfm>(runtime::stack_afm_parameters(c, a.start), *map.map);
             });
             return a;
           }),
           py::arg("surface") = "synthetic:tips", py::arg("config") = py::none(), py::arg("seed") = 1, py::kw_only(),
           py::arg("start") = py::none(), py::arg("clearance") = py::none(),
           "The instrument of `config` (an experiment TOML file or a dict of its sections; default the paper's) "
           "over `surface` (a read_scan spec or a Channel, heights in m), noise seeded by `seed`: the undeflected "
           "tip `clearance` [m] (default 20e-9) above the highest pixel, or at `start` (x, y, z in S [m]).")
      .def_property_readonly(
          "start", [](const Afm& a) { return vec(a.start); },
          "The surface point the tip starts over (or the given start) in S [m].")
      .def(
          "command",
          [](Afm& a, double x, double y, double z, bool hold) {
            if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)))
              throw InvalidParameter("x, y, z", "(not finite)", "must be finite [m]");
            control::StageCommand cmd;
            cmd.p_ST_ref = Vec3(x, y, z);
            cmd.hold = hold;
            a.afm->command(cmd);
          },
          py::arg("x"), py::arg("y"), py::arg("z"), py::arg("hold") = false,
          "The stage setpoint p_ST: x, y, z of the tip in S [m], absolute (coarse + fine; at rest the tip is at "
          "start + (0, 0, clearance), reading()[\"p_ST\"]).")
      .def(
          "step",
          [](Afm& a, double dt) {
            if (!(std::isfinite(dt) && dt > 0.0)) throw InvalidParameter("dt", dt, "must be finite and > 0 [s]");
            a.afm->step(dt);
          },
          py::arg("dt"), "Advances the instrument by dt [s] towards the commanded setpoint.")
      .def(
          "reading", [](const Afm& a) { return reading_dict(a.afm->reading()); },
          "The sensors' latest reading: t [s], sequence, p_ST, v_ST (x, y, z in S [m], [m/s]), bridge_voltage, "
          "lateral_voltage [V], deflection, lateral_deflection [m], f_T_S (the estimated tip force [N]), in_contact.")
      .def(
          "reset", [](Afm& a) { a.afm->reset(); },
          "Back to rest at the start: fresh contact state, the noise seed restarted, fault and counters cleared.")
      .def(
          "follow",
          [](Afm& a, const py::array_t<double, py::array::c_style | py::array::forcecast>& setpoints, double dt) {
            if (setpoints.ndim() != 2 || setpoints.shape(1) != 3)
              throw InvalidParameter("setpoints", "(array)", "must be rows of x, y, z [m]");
            const auto n = static_cast<std::size_t>(setpoints.shape(0));
            py::array_t<double> table({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(kFollowColumns.size())});
            const double* p = setpoints.data();
            double* out = table.mutable_data();
            {
              py::gil_scoped_release release;
              const std::size_t cols = kFollowColumns.size();
              for (std::size_t i = 0; i < n; ++i) {
                control::StageCommand cmd;
                cmd.p_ST_ref = Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
                cmd.hold = false;
                a.afm->command(cmd);
                a.afm->step(dt);
                const slave::SlaveReading& r = a.afm->reading();
                const slave::SimulatedAfmTruth t = a.afm->truth();
                double* row = out + i * cols;
                const double v[] = {r.t,
                                    r.p_ST.x(),
                                    r.p_ST.y(),
                                    r.p_ST.z(),
                                    r.f_T_S.x(),
                                    r.f_T_S.y(),
                                    r.f_T_S.z(),
                                    r.deflection,
                                    r.in_contact ? 1.0 : 0.0,
                                    t.tip != nullptr ? t.tip->gap_undeflected : 0.0};
                for (std::size_t k = 0; k < cols; ++k) row[k] = v[k];
              }
            }
            return columns_dict(table, kFollowColumns);
          },
          py::arg("setpoints"), py::arg("dt"),
          "Commands each setpoint row (x, y, z in S [m]) for one step of dt [s] (GIL released); returns arrays t, "
          "p_ST_*, f_T_S_*, deflection, contact and gap (the undeflected tip-sample separation, truth).")
      .def_property_readonly("status",
                             [](const Afm& a) {
                               const slave::SlaveStatus& s = a.afm->status();
                               py::dict d;
                               d["flags"] = s.flags;
                               d["fault"] = slave::to_string(s.fault);
                               d["max_force"] = s.max_force;
                               d["peak_force"] = s.peak_force;
                               return d;
                             })
      .def_property_readonly(
          "truth",
          [](const Afm& a) {
            const slave::SimulatedAfmTruth t = a.afm->truth();
            py::dict d;
            d["p_base_S"] = vec(t.p_base_S);
            if (t.tip != nullptr) {
              d["gap"] = t.tip->gap_undeflected;
              d["f_T_S"] = vec(t.tip->f_T_S);
              d["p_ST"] = vec(t.tip->p_ST);
            }
            return d;
          },
          "The simulation's truth: the undeflected apex p_base_S, the gap g0, the true force.")
      .def_property_readonly(
          "kz", [](const Afm& a) { return a.afm->cantilever().kz(); }, "[N/m]");
}

}  // namespace telenano::python
