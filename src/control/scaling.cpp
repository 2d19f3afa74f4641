#include "telenano/control/scaling.hpp"

#include <cmath>

#include <Eigen/LU>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::control {

Mat3 phantom_to_sample() {
  Mat3 r;
  r << 1, 0, 0,  //
      0, 0, -1,  //
      0, 1, 0;
  return r;
}

void validate(const Scaling& s) {
  require_closed_interval("position_scale", s.position_scale, kMinPositionScale, kMaxPositionScale);
  require_closed_interval("force_scale", s.force_scale, kMinForceScale, kMaxForceScale);
  if (!s.R_SD.allFinite()) throw InvalidParameter("R_SD", "non-finite", "must be a rotation matrix");
  const double orth = (s.R_SD.transpose() * s.R_SD - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-9) throw InvalidParameter("R_SD", orth, "R^T R - I deviates: must be orthonormal");
  const double det = s.R_SD.determinant();
  if (std::abs(det - 1.0) > 1e-9) throw InvalidParameter("R_SD", det, "determinant must be +1 (no mirror)");
}

}  // namespace telenano::control
