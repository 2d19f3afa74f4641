#include "telenano/core/validate.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "telenano/core/error.hpp"

namespace telenano {

double require_finite(std::string_view name, double value) {
  if (!std::isfinite(value)) throw InvalidParameter(name, value, "must be a finite number");
  return value;
}

double require_positive(std::string_view name, double value) {
  require_finite(name, value);
  if (!(value > 0.0)) throw InvalidParameter(name, value, "must be > 0");
  return value;
}

double require_non_negative(std::string_view name, double value) {
  require_finite(name, value);
  if (!(value >= 0.0)) throw InvalidParameter(name, value, "must be >= 0");
  return value;
}

double require_open_interval(std::string_view name, double value, double lo, double hi) {
  require_finite(name, value);
  if (!(value > lo && value < hi)) throw InvalidParameter(name, value, fmt::format("must lie in ({:g}, {:g})", lo, hi));
  return value;
}

double require_closed_interval(std::string_view name, double value, double lo, double hi) {
  require_finite(name, value);
  if (!(value >= lo && value <= hi))
    throw InvalidParameter(name, value, fmt::format("must lie in [{:g}, {:g}]", lo, hi));
  return value;
}

namespace {

template <class Check>
const Vec3& each_axis(std::string_view name, const Vec3& value, Check check) {
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) check(fmt::format("{}.{}", name, kAxis[i]), value[i]);
  return value;
}

}  // namespace

const Vec3& require_finite(std::string_view name, const Vec3& value) {
  return each_axis(name, value, [](const std::string& n, double v) { require_finite(n, v); });
}

const Vec3& require_non_negative(std::string_view name, const Vec3& value) {
  return each_axis(name, value, [](const std::string& n, double v) { require_non_negative(n, v); });
}

}  // namespace telenano
