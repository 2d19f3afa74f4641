// Specifications of common haptic devices, for checking scaling and gains
// against real hardware (docs/devices.md has the same table with notes).
//
// Every figure says where it comes from. Datasheet figures are the vendor's
// published minimums ("> 0.88 N" is entered as 0.88 N). The closed-loop
// damping is not published by any of these vendors (OpenHaptics reports it at
// run time as HD_NOMINAL_MAX_DAMPING), and Novint published neither a
// continuous force nor a stiffness for the Falcon: those entries are our
// conservative estimates and are marked as such in `estimated`.
#pragma once

#include <array>
#include <string_view>

#include "telenano/master/haptic_device.hpp"

namespace telenano::master {

// Which fields of a table entry are estimates rather than datasheet figures.
enum EstimatedField : unsigned {
  kEstimatedNone = 0,
  kEstimatedContinuousForce = 1u << 0,
  kEstimatedStiffness = 1u << 1,
  kEstimatedDamping = 1u << 2,
  kEstimatedMass = 1u << 3,
};

struct DeviceSpecEntry {
  DeviceSpec spec;                      // the figures, SI
  std::string_view key;                 // short lookup name (lower case, no spaces)
  std::string_view source;              // where the datasheet figures come from
  unsigned estimated = kEstimatedNone;  // EstimatedField bits
};

// SensAble/3D Systems/Novint devices. Stiffness is the weakest axis.
inline constexpr std::array<DeviceSpecEntry, 5> kDeviceSpecs{{
    {{"SensAble PHANToM Omni", 6, 3, {0.160, 0.120, 0.070}, 0.035, 3.3, 0.88, 1020.0, 3.0, 1000.0, 0.055e-3, 0.045},
     "omni",
     "SensAble PHANToM Omni datasheet (2004-2012): workspace 160 W x 120 H x 70 D mm, peak 3.3 N, "
     "continuous 0.88 N, stiffness x 1.26 / y 2.31 / z 1.02 N/mm, > 450 dpi (0.055 mm), "
     "apparent mass ~45 g",
     kEstimatedDamping},
    {{"3D Systems Touch", 6, 3, {0.160, 0.120, 0.070}, 0.035, 3.3, 0.88, 1020.0, 3.0, 1000.0, 0.055e-3, 0.045},
     "touch",
     "3D Systems Touch (formerly Geomagic Touch) datasheet: workspace > 160 W x 120 H x 70 D mm, "
     "peak 3.3 N, continuous (24 h) > 0.88 N, stiffness x > 1.26 / y > 2.31 / z > 1.02 N/mm, "
     "~0.055 mm, apparent mass ~45 g",
     kEstimatedDamping},
    {{"3D Systems Touch X", 6, 3, {0.160, 0.120, 0.120}, 0.060, 7.9, 1.75, 1480.0, 4.0, 1000.0, 0.023e-3, 0.0},
     "touchx",
     "3D Systems Touch X (formerly Geomagic Touch X / PHANToM Desktop) datasheet: workspace "
     "160 W x 120 H x 120 D mm, peak 7.9 N, continuous (24 h) 1.75 N, stiffness x 1.86 / y 2.35 / "
     "z 1.48 N/mm, ~0.023 mm",
     kEstimatedDamping},
    {{"3D Systems PHANToM Premium 1.5",
      6,
      3,
      {0.381, 0.267, 0.191},
      0.0955,
      8.5,
      1.4,
      3500.0,
      5.0,
      1000.0,
      0.03e-3,
      0.075},
     "premium15",
     "3D Systems PHANToM Premium 1.5 datasheet: workspace 381 W x 267 H x 191 D mm, peak 8.5 N, "
     "continuous (24 h) 1.4 N, stiffness 3.5 N/mm, 860 dpi (0.03 mm), apparent mass < 75 g; "
     "6 DOF sensed with the encoder gimbal",
     kEstimatedDamping},
    {{"Novint Falcon", 3, 3, {0.1016, 0.1016, 0.1016}, 0.0508, 8.9, 2.0, 1000.0, 2.0, 1000.0, 0.0635e-3, 0.0},
     "falcon",
     "Novint Falcon product sheet: workspace 4 x 4 x 4 in (101.6 mm), force > 2 lbf (8.9 N), "
     "> 400 dpi (0.0635 mm), 1 kHz USB servo loop; continuous force and stiffness not published "
     "(entries are conservative estimates)",
     kEstimatedContinuousForce | kEstimatedStiffness | kEstimatedDamping},
}};

// The entry whose key or model equals `name` (case-insensitive). Throws
// InvalidParameter("device", name, ...) listing the known keys. Not real-time.
const DeviceSpecEntry& find_device_spec(std::string_view name);

}  // namespace telenano::master
