#include "telenano/deformation/contact_dent.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/deformation/elastic_reference.hpp"
#include "telenano/deformation/surface_deformer.hpp"
#include "telenano/physics/materials.hpp"

namespace telenano::deformation {
namespace {

constexpr double kR = 30e-9;  // the paper's tip radius [m]

double e_star(const char* sample) {
  return physics::reduced_modulus(physics::material("Si").elastic(), physics::material(sample).elastic());
}

physics::MaugisDugdaleContact md_contact(const char* sample) {
  const auto& tip = physics::material("Si");
  const auto& s = physics::material(sample);
  physics::MaugisDugdaleParameters p;
  p.radius = kR;
  p.tip = tip.elastic();
  p.sample = s.elastic();
  p.work_of_adhesion = physics::work_of_adhesion_from_hamaker(physics::combined_hamaker(tip.hamaker, s.hamaker));
  p.z0 = 0.3e-9;
  return physics::MaugisDugdaleContact(p);
}

// Half-depth half-width of the dent drawn on a flat 0.2 nm-pixel scan [m],
// to +-0.2 nm.
double drawn_half_width(const Dent& dent) {
  constexpr double h = 0.2e-9;
  SurfaceDeformer d(surface::make_height_map(401, 401, 401 * h, 401 * h), {});
  d.touch({200.5 * h, 200.5 * h, dent.depth, dent.contact_radius});
  std::size_t n = 0;
  for (std::size_t c = 200; c < 401; ++c)
    if (d.deformed().at(200, c) < -0.5 * dent.depth) ++n;
  return static_cast<double>(n) * h;
}

TEST(ContactDent, HertzFormulas) {
  const Dent d = hertz_dent_at_load(10e-9, kR, 50e9);
  EXPECT_NEAR(d.contact_radius * d.contact_radius * d.contact_radius, 3 * 10e-9 * kR / (4 * 50e9), 1e-12 * 1e-27);
  EXPECT_DOUBLE_EQ(d.depth, d.contact_radius * d.contact_radius / kR);
  const Dent z = hertz_dent_at_depth(d.depth, kR);
  EXPECT_NEAR(z.contact_radius, d.contact_radius, 1e-12 * d.contact_radius);
  EXPECT_EQ(hertz_dent_at_load(-1.0, kR, 50e9).contact_radius, 0.0);
  EXPECT_EQ(hertz_dent_at_depth(std::nan(""), kR).depth, 0.0);
}

TEST(ContactDent, WidthGrowsAsTheMaterialSoftens) {
  // Same load on ever softer samples: E* falls, a, q and d0 grow, and so
  // does the width of the dent on the grid.
  const char* by_stiffness[] = {"Si3N4", "Si", "SiO2", "HOPG", "polystyrene"};
  double prev_estar = 1e30, prev_a = 0.0, prev_d0 = 0.0, prev_width = 0.0;
  for (const char* s : by_stiffness) {
    const double es = e_star(s);
    const Dent dent = hertz_dent_at_load(20e-9, kR, es);
    const double width = drawn_half_width(dent);
    EXPECT_LT(es, prev_estar) << s;
    EXPECT_GT(dent.contact_radius, prev_a) << s;
    EXPECT_GT(dent.depth, prev_d0) << s;
    EXPECT_GE(width, prev_width) << s;
    prev_estar = es;
    prev_a = dent.contact_radius;
    prev_d0 = dent.depth;
    prev_width = width;
  }
  // Si3N4 -> polystyrene is a factor 32.6 in E*: 3.19x the width.
  EXPECT_GT(prev_width, 2.9 * drawn_half_width(hertz_dent_at_load(20e-9, kR, e_star("Si3N4"))));
}

TEST(ContactDent, MaugisDugdaleAtTheSameDepthIsWiderOnSofterSamples) {
  // The paper: "with the same depth value, soft surfaces give wider deformed
  // areas". Hertz cannot say it (a = sqrt(R d0)); adhesion does.
  const double depth = 1e-9;
  const Dent hard = md_dent_at_depth(md_contact("Si"), depth);
  const Dent soft = md_dent_at_depth(md_contact("polystyrene"), depth);
  const double hertz = hertz_dent_at_depth(depth, kR).contact_radius;
  EXPECT_EQ(hard.depth, depth);
  EXPECT_GT(hard.contact_radius, hertz);
  EXPECT_GT(soft.contact_radius, 1.05 * hard.contact_radius);
}

TEST(ContactDent, MaugisDugdaleLoadAndDepthAgree) {
  const auto md = md_contact("SiO2");
  for (double load : {0.0, 5e-9, 50e-9}) {
    const Dent by_load = md_dent_at_load(md, load);
    const Dent by_depth = md_dent_at_depth(md, by_load.depth);
    EXPECT_NEAR(by_depth.contact_radius, by_load.contact_radius, 1e-6 * by_load.contact_radius) << load;
  }
  // Adhesion: at zero load the contact is open (a > 0) and shallower than Hertz would need.
  EXPECT_GT(md_dent_at_load(md, 0.0).contact_radius, 0.0);
  // At high load MD tends to Hertz (within 15 % at 100 nN here).
  const Dent big = md_dent_at_load(md, 100e-9);
  EXPECT_NEAR(big.contact_radius, hertz_dent_at_load(100e-9, kR, md.reduced_modulus()).contact_radius,
              0.15 * big.contact_radius);
  // Pulled apart beyond jump-off: no contact.
  const Dent gone = md_dent_at_depth(md, -10e-9);
  EXPECT_EQ(gone.contact_radius, 0.0);
}

// The request `telenano deform` makes: a table sample gives the Maugis-Dugdale
// dent of that pair (w from the Hamaker constants, z0 = 0.3 nm), E and nu a
// Hertz dent, and every bad field is named.
TEST(ContactDent, ARequestChoosesTheModelItsSampleAllows) {
  DentRequest r;
  r.material = "polystyrene";
  r.depth = 2e-9;
  DentChoice c = choose_dent(r);
  EXPECT_STREQ(c.model, "maugis-dugdale");
  EXPECT_EQ(c.dent.contact_radius, md_dent_at_depth(md_contact("polystyrene"), 2e-9).contact_radius);
  r.depth.reset();
  r.load = 50e-9;
  c = choose_dent(r);
  EXPECT_EQ(c.dent.contact_radius, md_dent_at_load(md_contact("polystyrene"), 50e-9).contact_radius);

  DentRequest h;
  h.youngs_modulus = 3e9;
  h.poisson = 0.34;
  h.load = 50e-9;
  c = choose_dent(h);
  EXPECT_STREQ(c.model, "hertz");
  const double es = physics::reduced_modulus(physics::material("Si").elastic(), {3e9, 0.34});
  EXPECT_EQ(c.dent.depth, hertz_dent_at_load(50e-9, kR, es).depth);
  DentRequest bare;
  bare.depth = 1e-9;
  EXPECT_EQ(choose_dent(bare).dent.contact_radius, std::sqrt(kR * 1e-9));

  auto refused = [](DentRequest q) -> std::string {
    try {
      choose_dent(q);
    } catch (const InvalidParameter& e) {
      return e.parameter();
    }
    return "accepted";
  };
  DentRequest q = r;
  q.radius = 0.0;
  EXPECT_EQ(refused(q), "radius");
  q = r;
  q.material = "cheese";
  EXPECT_EQ(refused(q), "material");
  q = r;
  q.tip_material = "cheese";
  EXPECT_EQ(refused(q), "tip_material");
  q = h;
  q.poisson.reset();
  EXPECT_EQ(refused(q), "poisson");
  q = h;
  q.poisson = 0.7;
  EXPECT_EQ(refused(q), "poisson");
  q = h;
  q.material = "Si";
  EXPECT_EQ(refused(q), "material");
  q = bare;
  q.depth.reset();
  q.load = 1e-9;
  EXPECT_EQ(refused(q), "load");  // a load needs a sample
  q = r;
  q.load = -1.0;  // below the pull-off
  EXPECT_EQ(refused(q), "load");
  q = r;
  q.depth = 1e-9;  // both
  EXPECT_EQ(refused(q), "depth");
}

}  // namespace
}  // namespace telenano::deformation
