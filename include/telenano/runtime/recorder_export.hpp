// Export of a session recording to CSV and HDF5 (`telenano export`).
//
// CSV: one file of samples, one row per tick, header line
//   t,tick,p_DM_x,p_DM_y,p_DM_z,v_DM_x,...,f_T_S_z,f_fed_S_x,f_fed_S_y,f_fed_S_z,
//   f_DM_x,...,deflection,passivity_energy,buttons,flags,contact,device_status,control_status
// (f_T_S the sensed tip force, f_fed_S the estimate scaled to the hand)
// (17 significant digits, SI), and beside it `<name>.events.csv` with
//   t,tick,code,value,text
// and, when the session has objects, `<name>.objects.csv` with
//   t,tick,id,kind,mode,present,x0,y0,z0,x1,y1,z1,radius,peak_strain,material,
// and, when it had virtual fixtures, `<name>.fixtures.csv` with
//   t,tick,f_DM_x,f_DM_y,f_DM_z,dp_ST_x,dp_ST_y,dp_ST_z,hold_z,force_limit,active,acting
// (their settings are in the events).
// HDF5 (when built with it, has_hdf5()): groups /samples, /events, /objects and /fixtures with
// one dataset per field (N, or N x 3 for vectors), each with a "unit"
// attribute, and root attributes format_version, sample_rate,
// created_unix_ns, description, tail_bytes_dropped.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "telenano/runtime/recorder_reader.hpp"

namespace telenano::runtime {

// One column of the samples CSV: its header name, unit ("" for a count or
// bit mask) and whether it holds an integer.
struct SampleColumn {
  std::string name;  // "t", "tick", "p_DM_x", ..., "control_status"
  std::string unit;  // "s", "m", "m/s", "N", "J", ""
  bool integer = false;
};

// The samples CSV's columns in file order (the Python API's
// Recording.samples() keys are the same).
const std::vector<SampleColumn>& sample_columns();

// Sample `s` as one value per sample_columns() entry (integers exactly,
// below 2^53). `row` must hold sample_columns().size() values. Real-time safe.
void sample_values(const LoopSample& s, std::span<double> row) noexcept;

// Writes the samples CSV to `out` and the events CSV next to it; returns the
// events file's path. Throws FileError.
std::filesystem::path export_csv(const Recording& recording, const std::filesystem::path& out);

// The objects CSV beside `out`, and its writer (export_csv calls it when
// the recording holds objects). Throws FileError.
std::filesystem::path objects_csv_path(const std::filesystem::path& out);
void export_objects_csv(const Recording& recording, const std::filesystem::path& out);
// The same for the fixture records.
std::filesystem::path fixtures_csv_path(const std::filesystem::path& out);
void export_fixtures_csv(const Recording& recording, const std::filesystem::path& out);

// Whether this build can write HDF5.
bool has_hdf5() noexcept;

// Writes `out` (truncating). Throws FileError on an HDF5 failure and Error
// when built without HDF5.
void export_hdf5(const Recording& recording, const std::filesystem::path& out);

}  // namespace telenano::runtime
