// The scaling advisor's formulas (control/scaling_advice.hpp).
#include "telenano/control/scaling_advice.hpp"

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::control {
namespace {

ScalingAdviceInput paper_input() {
  ScalingAdviceInput in;              // alpha_p 1e-6, alpha_f 5e6, kz 8 N/m (configs/paper.toml)
  in.tip.max_force = 2.9e-6;          // [N]: about the paper sensor's full scale
  in.tip.force_resolution = 8.8e-11;  // [N]: about one ADC step
  in.k_max = 5000.0;                  // [N/m]
  in.device_peak_force = 3.3;         // [N]: a Touch
  return in;
}

TEST(ScalingAdvice, ThePapersScalesFeelFortyNewtonsPerMetre) {
  ScalingAdviceInput in = paper_input();
  const ScalingAdvice rigid = advise_scaling(in);
  EXPECT_NEAR(rigid.felt_stiffness, 40.0, 1e-9);  // 5e6 x 1e-6 x 8 N/m
  EXPECT_DOUBLE_EQ(rigid.margin, rigid.k_max / rigid.felt_stiffness);
  EXPECT_NEAR(rigid.max_force, 5e6 * 2.9e-6, 1e-9);
  EXPECT_NEAR(rigid.force_resolution, 5e6 * 8.8e-11, 1e-15);
  // A contact in series softens what the hand feels: 1 / (1/8 + 1/1600) N/m.
  in.tip.contact_stiffness = 1600.0;
  const ScalingAdvice series = advise_scaling(in);
  EXPECT_NEAR(series.tip_stiffness, 1.0 / (1.0 / 8.0 + 1.0 / 1600.0), 1e-12);
  EXPECT_NEAR(series.felt_stiffness, 40.0, 0.01 * 40.0);
  EXPECT_LT(series.felt_stiffness, 40.0);
}

TEST(ScalingAdvice, WarnsWhenTheFeltStiffnessOrTheForcePassTheDevice) {
  ScalingAdviceInput in = paper_input();
  in.tip.max_force = 80e-9;  // the paper's pull-off: 0.4 N at the hand
  ScalingAdvice a = advise_scaling(in);
  EXPECT_TRUE(a.warnings.empty());
  EXPECT_FALSE(a.stiffness_exceeded);
  EXPECT_FALSE(a.force_exceeded);
  in.force_scale = 1e9;  // 8000 N/m felt, 80 N reflected
  a = advise_scaling(in);
  EXPECT_TRUE(a.stiffness_exceeded);
  EXPECT_TRUE(a.force_exceeded);
  ASSERT_EQ(a.warnings.size(), 2u);
  EXPECT_NE(a.warnings[0].find("Z-width"), std::string::npos);
  EXPECT_NE(a.warnings[1].find("peak force"), std::string::npos);
  EXPECT_LT(a.margin, 1.0);
}

TEST(ScalingAdvice, BadInputNamesTheValue) {
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    ScalingAdviceInput in = paper_input();
    in.position_scale = bad;
    try {
      advise_scaling(in);
      FAIL() << bad;
    } catch (const InvalidParameter& e) {
      EXPECT_EQ(e.parameter(), "alpha_p");
    }
  }
  ScalingAdviceInput in = paper_input();
  in.k_max = 0.0;
  EXPECT_THROW(advise_scaling(in), InvalidParameter);
}

}  // namespace
}  // namespace telenano::control
