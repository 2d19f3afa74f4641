// The rectangular cantilever's mechanics (paper eqs. 1-4): the same document
// as `telenano cantilever --json` (slave::cantilever_report).
#include "telenano/physics/cantilever.hpp"

#include <optional>

#include "bindings.hpp"
#include "telenano/core/constants.hpp"
#include "telenano/slave/cantilever_report.hpp"

namespace telenano::python {

void bind_cantilever(py::module_& m) {
  m.def(
      "cantilever",
      [](double length, double width, double thickness, double tip_height, double tilt_deg, double poisson,
         std::optional<double> kz, std::optional<double> youngs, std::optional<double> yield,
         std::optional<double> density, double temperature, double sensitivity) {
        physics::CantileverParameters p;
        p.length = length;
        p.width = width;
        p.thickness = thickness;
        p.tip_height = tip_height;
        p.tilt = tilt_deg * kPi / 180.0;
        p.poisson = poisson;
        p.kz = kz;
        p.youngs_modulus = youngs;
        p.yield_strength = yield;
        p.density = density;
        try {
          return to_python(slave::cantilever_report(physics::Cantilever(p), temperature, sensitivity));
        } catch (const InvalidParameter& e) {
          // The library checks the tilt in radians; the argument is in degrees.
          if (e.parameter() == "tilt") throw InvalidParameter("tilt_deg", tilt_deg, "must lie in [0, 90) deg");
          throw;
        }
      },
      py::arg("length"), py::arg("width"), py::arg("thickness"), py::arg("tip_height"), py::kw_only(),
      py::arg("tilt_deg") = 0.0, py::arg("poisson") = 0.27, py::arg("kz") = py::none(),
      py::arg("youngs_modulus") = py::none(), py::arg("yield_strength") = py::none(), py::arg("density") = py::none(),
      py::arg("temperature") = kRoomTemperature, py::arg("sensitivity") = slave::kPaperNormalSensitivity,
      "A rectangular beam's figures in SI: the keys of `telenano cantilever --json` (kz, S, kxz, k_phi, ky, kx, "
      "dtheta_per_fx, dtheta_per_fz, torsion_design_ratio, thermal_noise, the lateral channel's keys; fz_max and "
      "dtheta_max with E and Sy; resonance_frequency with a density).");
}

}  // namespace telenano::python
