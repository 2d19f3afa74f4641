// Sliding friction of the tip on the sample.
#pragma once

namespace telenano::physics {

// Amontons' law extended by adhesion (Derjaguin): F_f = mu (F_n + F_adh) [N],
// with F_n the normal load [N] (> 0 pressing) and F_adh >= 0 the magnitude of
// the adhesive (pull-off) force [N]: friction persists at negative load until
// the tip pulls off. Returns 0 when F_n + F_adh <= 0 or for NaN input.
// mu [-] >= 0 is the friction coefficient. Real-time safe.
double amontons_friction(double mu, double normal_load, double adhesion_force) noexcept;

// Bowden-Tabor single-asperity friction F_f = tau pi a^2 [N] with interfacial
// shear strength tau [Pa] and contact radius a [m] (e.g. from Maugis-Dugdale):
// the law AFM friction follows for one elastic contact (Carpick et al.).
// Returns 0 for a <= 0 or NaN. Real-time safe.
double shear_strength_friction(double shear_strength, double contact_radius) noexcept;

// Lateral friction force vector direction: opposes the sliding velocity.
// Writes fx, fy [N] of magnitude `magnitude` [N] opposite to (vx, vy) [m/s];
// zero when the speed is below `stick_speed` [m/s] (no direction defined).
void friction_vector(double magnitude, double vx, double vy, double stick_speed, double& fx, double& fy) noexcept;

}  // namespace telenano::physics
