// Checks for user-supplied parameters at setup time.
//
// Each returns the value when it is acceptable and throws InvalidParameter
// naming the parameter otherwise. NaN fails every check. Not real-time safe
// (may throw and allocate the message).
#pragma once

#include <string_view>

#include "telenano/core/math.hpp"

namespace telenano {

// Finite (not NaN, not +-inf).
double require_finite(std::string_view name, double value);
// Finite and > 0.
double require_positive(std::string_view name, double value);
// Finite and >= 0.
double require_non_negative(std::string_view name, double value);
// Finite and lo < value < hi (open interval).
double require_open_interval(std::string_view name, double value, double lo, double hi);
// Finite and lo <= value <= hi (closed interval).
double require_closed_interval(std::string_view name, double value, double lo, double hi);

// Each axis of a vector: finite, or finite and >= 0. The error names the
// axis as "<name>.x", "<name>.y" or "<name>.z".
const Vec3& require_finite(std::string_view name, const Vec3& value);
const Vec3& require_non_negative(std::string_view name, const Vec3& value);

}  // namespace telenano
