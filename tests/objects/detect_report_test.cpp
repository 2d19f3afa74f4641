// The detection's document (detect_report.cpp): one entry per particle, in
// the detection's order, with its figures in SI.
#include "telenano/objects/detect_report.hpp"

#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "detect_fixtures.hpp"

namespace telenano::objects {
namespace {

TEST(DetectReport, ListsEveryParticleWithItsApexRadiusAndHeight) {
  const std::vector<TrueParticle> ps = {{300e-9, 400e-9, 10e-9}, {700e-9, 600e-9, 15e-9}};
  const Detection d = detect_particles(scan_of(ps).map, {}, "scan");
  ASSERT_EQ(d.particles.size(), 2u);
  const nlohmann::json j = detection_report(d);
  EXPECT_EQ(j["count"].get<std::size_t>(), 2u);
  ASSERT_EQ(j["objects"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const nlohmann::json& o = j["objects"][i];
    const DetectedParticle& p = d.particles[i];
    EXPECT_EQ(o["id"].get<std::size_t>(), i + 1);
    EXPECT_EQ(o["type"], "sphere");
    EXPECT_EQ(o["x"].get<double>(), p.x);
    EXPECT_EQ(o["y"].get<double>(), p.y);
    EXPECT_EQ(o["radius"].get<double>(), p.radius);
    EXPECT_EQ(o["height"].get<double>(), p.height);
    EXPECT_EQ(o["base_z"].get<double>(), p.base_z);
    EXPECT_EQ(o["width"].get<double>(), p.width);
  }
  EXPECT_EQ(detection_report(Detection{})["count"].get<std::size_t>(), 0u);
}

}  // namespace
}  // namespace telenano::objects
