#include "telenano/core/validate.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string message_of(auto&& f) {
  try {
    f();
  } catch (const InvalidParameter& e) {
    return e.what();
  }
  return {};
}

TEST(Validate, AcceptsValuesInRange) {
  EXPECT_EQ(require_positive("radius", 30e-9), 30e-9);
  EXPECT_EQ(require_non_negative("humidity", 0.0), 0.0);
  EXPECT_EQ(require_open_interval("poisson", 0.3, -1.0, 0.5), 0.3);
  EXPECT_EQ(require_closed_interval("humidity", 1.0, 0.0, 1.0), 1.0);
}

TEST(Validate, RejectsNaNEverywhere) {
  EXPECT_THROW(require_finite("x", kNaN), InvalidParameter);
  EXPECT_THROW(require_positive("x", kNaN), InvalidParameter);
  EXPECT_THROW(require_non_negative("x", kNaN), InvalidParameter);
  EXPECT_THROW(require_open_interval("x", kNaN, 0, 1), InvalidParameter);
  EXPECT_THROW(require_closed_interval("x", kNaN, 0, 1), InvalidParameter);
  EXPECT_THROW(require_positive("x", kInf), InvalidParameter);
}

TEST(Validate, MessageNamesParameterValueAndRule) {
  const auto msg = message_of([] { require_open_interval("poisson", 0.5, -1.0, 0.5); });
  EXPECT_NE(msg.find("poisson"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(-1, 0.5)"), std::string::npos) << msg;
  try {
    require_positive("radius", -1.0);
    FAIL() << "no exception";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "radius");
  }
}

TEST(Validate, BoundariesOfOpenAndClosedIntervals) {
  EXPECT_THROW(require_open_interval("nu", -1.0, -1.0, 0.5), InvalidParameter);
  EXPECT_NO_THROW(require_closed_interval("h", 0.0, 0.0, 1.0));
  EXPECT_THROW(require_positive("k", 0.0), InvalidParameter);
  EXPECT_THROW(require_non_negative("k", -1e-300), InvalidParameter);
}

TEST(Validate, EachAxisOfAVectorIsCheckedAndNamed) {
  EXPECT_EQ(require_non_negative("kp", Vec3(1.0, 0.0, 2.0)), Vec3(1.0, 0.0, 2.0));
  try {
    require_non_negative("kp", Vec3(1.0, -1.0, 2.0));
    FAIL() << "a negative y accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "kp.y");
  }
  try {
    require_finite("stage p_min", Vec3(0.0, 0.0, std::nan("")));
    FAIL() << "a NaN z accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "stage p_min.z");
  }
}

}  // namespace
}  // namespace telenano
