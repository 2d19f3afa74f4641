// The elastic half-space reference for the fuzzy dent, and the calibration of
// the fuzzy spread against it (docs/deformation.md).
//
// Reference: the Boussinesq surface displacement under the Hertz pressure
// p(r) = p0 sqrt(1 - r^2/a^2) (Johnson, Contact Mechanics, 1985, eqs. 3.41a/b,
// with 1/E* for the two bodies), downward positive:
//   r <= a:  u_z = pi p0 (2 a^2 - r^2) / (4 a E*)
//   r >  a:  u_z = p0 / (2 a E*) [(2 a^2 - r^2) asin(a/r) + a sqrt(r^2 - a^2)]
// With p0 = 2 a E* / (pi R) the centre value is a^2 / R = d0, so in terms of
// rho = r / a the shape u_z / d0 = f(rho) is the same for every load and
// material: f = 1 - rho^2/2 inside, (1/pi)[(2 - rho^2) asin(1/rho) +
// sqrt(rho^2 - 1)] outside, decaying as 4 / (3 pi rho) far away.
// The fuzzy dent of a flat scan is d0 exp(-(r/q)^2) with q = k a: a Gaussian
// cannot follow that 1/r tail, so the fit is judged over the disc r <= W a
// (W = kCalibrationWindow = 4, where f falls to 0.107), the area in which the
// elastic dent is deeper than a tenth of d0.
// Only the Hertz distribution is implemented as reference; the MD (Hertz +
// Dugdale) distribution is not (see docs/deformation.md, "Limits").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace telenano::deformation {

// Calibrated k in q = k a: the minimiser of shape_rms(k, kCalibrationWindow)
// (calibrate_spread() recomputes it; a test keeps the two equal).
inline constexpr double kSpreadPerContactRadius = 1.5887;
// Disc radius of the shape comparison, in contact radii [-].
inline constexpr double kCalibrationWindow = 4.0;
// Bound on the RMS shape difference / d0 that calibration_report() rows keep
// (continuum 0.1045 plus the grid's sampling; the tests assert it).
inline constexpr double kShapeRmsBound = 0.115;

// Elastic shape u_z / d0 at rho = r / a >= 0 [-] (f above). Real-time safe.
double hertz_shape(double rho) noexcept;

// Boussinesq displacement under the Hertz pressure [m], downward positive, at
// distance r [m] from the axis for contact radius a [m] > 0 and centre
// displacement d0 [m] (= a^2 / R). Real-time safe.
double hertz_surface_displacement(double r, double contact_radius, double depth) noexcept;

// Area-weighted RMS over the disc rho <= window of exp(-(rho/k)^2) - f(rho)
// [-, relative to d0] (midpoint rule, 4000 rings: converged to 1e-7).
double shape_rms(double k, double window = kCalibrationWindow) noexcept;

struct SpreadFit {
  double k = 0.0;    // best k [-]
  double rms = 0.0;  // shape_rms at k [-]
};
// Golden-section minimisation of shape_rms over k in [0.5, 4] (to 1e-7).
SpreadFit calibrate_spread(double window = kCalibrationWindow) noexcept;

// ---- the report over loads and materials ---------------------------------

struct ReportOptions {
  std::string tip_material = "Si";                              // tip, from physics::materials()
  double tip_radius = 30e-9;                                    // R [m] (the paper's tip)
  std::vector<double> loads{1e-9, 3e-9, 10e-9, 30e-9, 100e-9};  // P [N]
  double pitch = 0.25e-9;                                       // pixel size of the flat test scan [m]
  double window = kCalibrationWindow;                           // comparison disc radius [contact radii]
  double subpixel_x = 0.3, subpixel_y = 0.2;                    // contact offset from a pixel centre [px]
};

struct ReportRow {
  std::string material;          // sample material
  double load = 0.0;             // P [N]
  double reduced_modulus = 0.0;  // E* [Pa]
  double contact_radius = 0.0;   // Hertz a [m]
  double depth = 0.0;            // Hertz d0 [m]
  double spread = 0.0;           // q = k a [m]
  std::size_t pixels = 0;        // pixels inside the disc r <= window a [-]
  double rms = 0.0;              // RMS of (fuzzy - elastic) / d0 over those pixels [-]
  double max_abs = 0.0;          // largest |fuzzy - elastic| / d0 there [-]
  double depth_error = 0.0;      // |dent at the contact point - d0| / d0 [-] (rule_output at (x0, y0))
};

struct CalibrationReport {
  double k = 0.0;                    // k used [-] (kSpreadPerContactRadius)
  double fitted_k = 0.0;             // calibrate_spread(window).k [-]
  double continuum_rms = 0.0;        // shape_rms(k, window) [-]
  double curvature_match_rms = 0.0;  // shape_rms(sqrt 2, window): k matching f's curvature at 0 [-]
  double bound = kShapeRmsBound;     // [-]
  double window = 0.0;               // [contact radii]
  double pitch = 0.0;                // [m]
  double worst_rms = 0.0;            // max over rows [-]
  std::vector<ReportRow> rows;       // every sample material x load
};

// Runs the real SurfaceDeformer on a flat scan for every sample material of
// physics::materials() and every load, against the Boussinesq reference at
// the same pixel centres. Not real-time safe (allocates; throws
// InvalidParameter for a bad option, naming it).
CalibrationReport calibration_report(const ReportOptions& options = {});

}  // namespace telenano::deformation
