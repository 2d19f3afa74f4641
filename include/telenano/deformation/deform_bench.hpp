// What `telenano bench deform` measures: one elastic deformation update
// (restore the last patch, write the new one) on 200, 1024 and 4096 px scans
// of the same 1 nm pitch, against a full-grid recompute of the 1024 px scan
// in the same run. Goal: every update <= 50 us, whatever the scan size. Not
// real-time code (it times the real-time code).
#pragma once

namespace telenano::deformation {

struct DeformBenchFigures {
  double update_us_200 = 0.0;           // [us per update]
  double update_us_1024 = 0.0;          // [us per update]
  double update_us_4096 = 0.0;          // [us per update]
  double full_recompute_us_1024 = 0.0;  // the whole 1024 px grid once [us]
};

// A 10 nm contact radius (a Si tip on polystyrene near 100 nN), 3 nm deep,
// circling 40 nm around the centre so that every update moves the patch.
DeformBenchFigures bench_deformation();

}  // namespace telenano::deformation
