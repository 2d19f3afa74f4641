#include "telenano/physics/materials.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::physics {
namespace {

TEST(Materials, TableIsCompleteAndPhysical) {
  for (const char* name : {"Si", "Si3N4", "SiO2", "mica", "HOPG", "Au", "polystyrene", "gold", "latex", "silica", "cnt"}) {
    const Material& m = material(name);
    EXPECT_GT(m.youngs_modulus, 1e9) << name;
    EXPECT_GT(m.poisson, -1.0);
    EXPECT_LT(m.poisson, 0.5);
    EXPECT_GT(m.density, 500.0);
    EXPECT_GT(m.hamaker, 1e-21);
    EXPECT_LT(m.hamaker, 1e-18);
  }
  EXPECT_EQ(materials().size(), 11u);
  EXPECT_DOUBLE_EQ(material("Si").youngs_modulus, 169e9);  // the paper's value
  // What objects need: a friction on the substrate for every object
  // material, a breaking strain and a wall for the nanotube.
  for (const char* name : {"gold", "latex", "silica", "cnt"}) {
    ASSERT_TRUE(material(name).friction) << name;
    EXPECT_GT(*material(name).friction, 0.0) << name;
    EXPECT_LT(*material(name).friction, 1.0) << name;
  }
  EXPECT_DOUBLE_EQ(*material("cnt").breaking_strain, 0.063);
  EXPECT_DOUBLE_EQ(*material("cnt").wall_thickness, 0.34e-9);
  EXPECT_FALSE(material("gold").breaking_strain);
  try {
    material("unobtainium");
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "material");
    EXPECT_NE(std::string(e.what()).find("Si3N4"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(combined_hamaker(4e-20, 1e-19), 2e-20 * std::sqrt(10.0));
  // A = 1e-19 J gives w ~ 0.097 J/m^2 with D0 = 0.165 nm
  EXPECT_NEAR(work_of_adhesion_from_hamaker(1e-19), 0.0975, 0.001);
}

}  // namespace
}  // namespace telenano::physics
