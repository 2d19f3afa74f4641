// What `telenano bench surface` measures: reading an n x n .gsf (64 MiB at
// 4096 px) and .gwy from the page cache against the memcpy rate of the same
// machine in the same run (goal: gsf >= 50 % of memcpy), and the cost of one
// bilinear sample (goal <= 50 ns). Not real-time code.
//
// The reads free each map before the next, as a program reloading a scan
// does, so the sample storage comes back from the kept blocks
// (sample_storage.hpp) like memcpy's already-touched buffers. Reads into
// fresh memory, which pay the kernel's page faults and zeroing, are timed
// apart against a memcpy into fresh memory of the same size.
#pragma once

#include <cstddef>

namespace telenano::surface {

struct SurfaceBenchFigures {
  double gsf_bytes = 0.0, gwy_bytes = 0.0;  // file sizes [B]
  double t_gsf = 0.0;                       // one .gsf read, median [s]
  double t_reuse = 0.0;                     // ... into a map that already has its storage [s]
  double t_gwy = 0.0;                       // one .gwy read [s]
  double t_memcpy = 0.0;                    // memcpy of the .gsf's byte count between touched buffers [s]
  double t_gsf_fresh = 0.0;                 // a .gsf read into fresh memory [s]
  double t_memcpy_fresh = 0.0;              // memcpy into fresh memory of the same size [s]
  double sample_bilinear_ns = 0.0;          // one bilinear sample within 1 um of a point [ns]
  double sample_bilinear_cold_ns = 0.0;     // ... spread over the whole map [ns]
};

// A rough n x n map (10 um, 30 nm correlation length) written to the
// temporary folder, read back and sampled. Throws FileError when the
// temporary folder cannot take the files.
SurfaceBenchFigures bench_surface_io(std::size_t n);

}  // namespace telenano::surface
