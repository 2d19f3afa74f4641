// What `telenano bench physics` measures: the exact Maugis-Dugdale force per
// call (the haptic loop's fast path) against a plain safeguarded-Newton solve
// of the same equations and closed-form DMT, on the same separations in the
// same run. Not real-time code (it times the real-time code).
#pragma once

namespace telenano::physics {

struct MdBenchFigures {
  double md_exact_ns = 0.0;   // MaugisDugdale::force: table guess + one Newton correction [ns/call]
  double md_newton_ns = 0.0;  // MaugisDugdale::force_newton from the bracket middle [ns/call]
  double dmt_ns = 0.0;        // dmt_force_bar, for scale [ns/call]
};

// The paper's pair (lambda 0.358) swept down and back through approach and
// retract, as a haptic loop would: attached and free states, contact and
// non-contact branches. Medians of 15 batches.
MdBenchFigures bench_md_force();

}  // namespace telenano::physics
