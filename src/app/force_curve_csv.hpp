// CSV output of an approach-retract force curve, shared by `contact md
// --sweep` and `demo`.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/physics/force_curve.hpp"

namespace telenano::app {

// Columns: leg, separation_m, force_N, contact_radius_m, state. Throws
// FileError when the file cannot be written.
inline void write_force_curve_csv(const std::string& path, const std::vector<physics::ForceCurveSample>& curve) {
  std::ofstream f(path);
  if (!f) throw FileError(path, "cannot open for writing");
  f << "leg,separation_m,force_N,contact_radius_m,state\n";
  for (const auto& s : curve)
    f << fmt::format("{},{:.9e},{:.9e},{:.9e},{}\n", s.approach ? "approach" : "retract", s.separation, s.force,
                     s.contact_radius, s.attached ? "attached" : "free");
  if (!f) throw FileError(path, "write failed");
}

}  // namespace telenano::app
