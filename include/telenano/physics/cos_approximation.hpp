// The Carpick-Ogletree-Salmeron (COS) approximation of the Maugis-Dugdale
// contact radius (Carpick, Ogletree, Salmeron, J. Colloid Interface Sci. 211
// (1999) 395), for comparison with the exact solution. Nondimensional in
// Johnson-Greenwood units (contact_hertz_dmt_jkr.hpp).
//
//   A(P) = A0 [(alpha + sqrt(1 - P / P_c)) / (1 + alpha)]^(2/3),
// alpha in [0, 1] (0: DMT, 1: JKR) from lambda by COS's fit
//   lambda = -0.924 ln(1 - 1.02 alpha),
// and, to predict from lambda alone, the pull-off load and zero-load radius
// by the fits of Pietrement & Troyon (J. Colloid Interface Sci. 226 (2000) 166):
//   P_c(lambda) = -7/4 + (1/4) (4.04 lambda^1.4 - 1) / (4.04 lambda^1.4 + 1),
//   A0(lambda)  = 1.54 + 0.279 (2.28 lambda^1.3 - 1) / (2.28 lambda^1.3 + 1).
// These fits are accurate to ~1 % against the exact MD solution.
#pragma once

namespace telenano::physics {

// alpha(lambda) = (1 - exp(-lambda / 0.924)) / 1.02, lambda >= 0 [-].
double cos_alpha(double lambda) noexcept;
// P_c(lambda) (negative) and A0(lambda) as above.
double cos_pull_off_bar(double lambda) noexcept;
double cos_zero_load_radius_bar(double lambda) noexcept;
// Contact radius A at load Pbar >= P_c; for Pbar < P_c the pull-off radius
// (the root is clamped; NaN-free). Real-time safe.
double cos_contact_radius_bar(double load_bar, double alpha, double pull_off_bar, double zero_load_radius_bar) noexcept;
// Convenience: everything from lambda.
double cos_contact_radius_bar(double load_bar, double lambda) noexcept;

}  // namespace telenano::physics
