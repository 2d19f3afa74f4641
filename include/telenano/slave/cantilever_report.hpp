// A cantilever's figures (paper eqs. 1-4) and its lateral channel as a named
// key-value document: what `telenano cantilever --json` prints and what the
// Python API (telenano.cantilever) returns. Both call this, so their keys
// cannot drift apart. Setup-time (allocates); not real-time safe.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "telenano/physics/cantilever.hpp"

namespace telenano::slave {

// Normal bridge sensitivity of the paper's instrument (Sec. 5) [m/V].
inline constexpr double kPaperNormalSensitivity = 34.4e-9;

// Keys: kz, S, kxz, k_phi, ky, kx [N/m, S -], dtheta_per_fx and
// dtheta_per_fz [m/N] (eq. 2), torsion_design_ratio (eq. 4, wH/(lt)),
// thermal_noise sqrt(kB T / kz) [m] at `temperature` [K], the lateral
// channel's k_lateral_N_per_m, torsion_fraction and
// lateral_sensitivity_m_per_V (from `normal_sensitivity` [m/V]); with E and
// Sy fz_max [N] and dtheta_max [m] (eq. 3); with a density
// resonance_frequency [Hz]. Throws InvalidParameter ("temperature",
// "sensitivity") for a value that is not finite and > 0.
nlohmann::json cantilever_report(const physics::Cantilever& cantilever, double temperature,
                                 double normal_sensitivity = kPaperNormalSensitivity);

}  // namespace telenano::slave
