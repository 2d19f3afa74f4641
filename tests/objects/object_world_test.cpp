#include "telenano/objects/object_world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::objects {
namespace {

// The rigid-rod model (one capsule per rod), which these tests pin.
ObjectWorldParameters rigid_rods() {
  ObjectWorldParameters p;
  p.rod_segment_length = 0.0;
  return p;
}

// A flat substrate at z = 0 over 2 um x 2 um, 10 nm pixels.
surface::HeightMap flat_map() { return surface::make_height_map(200, 200, 2e-6, 2e-6); }

Sphere gold(double x, double y, double r = 25e-9) {
  Sphere s;
  s.centre_S = Vec3(x, y, 0.0);
  s.radius = r;
  s.material = "gold";
  return s;
}

Rod tube(double x0, double y0, double x1, double y1, double r) {
  Rod o;
  o.end0_S = Vec3(x0, y0, 0.0);
  o.end1_S = Vec3(x1, y1, 0.0);
  o.radius = r;
  o.material = "cnt";
  return o;
}

Scene rested(Scene s, const surface::HeightMap& map) {
  rest_on(s, map, "test");
  return s;
}

// The tip centre touching object o from the direction `from` (unit, xy).
Vec3 tip_beside(const ObjectState& o, const Vec3& at, const Vec3& from, double tip_radius = 30e-9) {
  return at + (o.radius + tip_radius) * from;
}

double min_pair_gap(const ObjectWorld& w) {
  double g = 1.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    for (std::size_t j = i + 1; j < w.size(); ++j) {
      const ObjectState &a = w.object(i), &b = w.object(j);
      g = std::min(g, (a.end0_S - b.end0_S).norm() - a.radius - b.radius);
    }
  }
  return g;
}

TEST(ObjectWorld, RefusesBadSetupNamingIt) {
  const surface::HeightMap map = flat_map();
  Scene s;
  s.spheres.push_back(gold(1e-6, 1e-6));
  const Scene r = rested(s, map);
  auto name_of = [&](ObjectWorldParameters p, Scene sc) -> std::string {
    try {
      ObjectWorld w(sc, map, p);
    } catch (const InvalidParameter& e) {
      return e.parameter();
    }
    return "accepted";
  };
  ObjectWorldParameters p;
  p.tip_radius = 0.0;
  EXPECT_EQ(name_of(p, r), "tip_radius");
  p = ObjectWorldParameters{};
  p.substrate_material = "mithril";
  EXPECT_EQ(name_of(p, r), "substrate_material");
  p = ObjectWorldParameters{};
  p.kinetic_fraction = 1.5;
  EXPECT_EQ(name_of(p, r), "kinetic_fraction");
  Scene bad = r;
  bad.spheres[0].material = "mithril";
  EXPECT_EQ(name_of(ObjectWorldParameters{}, bad), "sphere 1 of 1: material");
  EXPECT_EQ(name_of(ObjectWorldParameters{}, r), "accepted");
}

// Gold on silicon: W = A_12 / (12 pi D0^2) with A_12 = sqrt(4.0e-19 x 1.9e-19),
// F_ad = 2 pi W R (DMT), N_s = m g + F_ad; the tip beside the sphere pushes
// at its centre's height, h = R: it rolls first, (xi N_s + mu_t N_t R) / R.
TEST(ObjectWorld, SphereStaysBelowTheThresholdAndRollsPastIt) {
  const surface::HeightMap map = flat_map();
  Scene s;
  s.spheres.push_back(gold(1e-6, 1e-6));
  ObjectWorld w(rested(s, map), map, rigid_rods());
  const ObjectState& o = w.object(0);
  EXPECT_NEAR(o.end0_S.z(), 25e-9, 1e-15);
  const double W = std::sqrt(4.0e-19 * 1.9e-19) / (12.0 * std::numbers::pi * 0.165e-9 * 0.165e-9);
  EXPECT_NEAR(o.adhesion, 2.0 * std::numbers::pi * W * 25e-9, 1e-3 * o.adhesion);
  const double Ns = o.adhesion + o.weight;
  EXPECT_LT(o.weight, 1e-7 * Ns);
  // The threshold F = (xi Ns + 0.3 F R) / R solved for F.
  const double F_thr = 0.0085 * Ns / 0.7;
  const Vec3 c = o.end0_S, tip = tip_beside(o, c, Vec3(-1.0, 0.0, 0.0));
  const PushReport below = w.push(0, Vec3(0.98 * F_thr, 0.0, 0.0), tip, 1e-6, 50.0);
  EXPECT_EQ(below.mode, PushMode::kStuck);
  EXPECT_NEAR(below.substrate_load, Ns, 1e-12 * Ns);
  EXPECT_NEAR(below.sphere.slide, 0.35 * Ns, 1e-9 * Ns);
  EXPECT_EQ(w.object(0).end0_S, c);
  const std::uint64_t v = w.version();
  const PushReport above = w.push(0, Vec3(1.02 * F_thr, 0.0, 0.0), tip, 1e-6, 50.0);
  EXPECT_EQ(above.mode, PushMode::kRolling);
  EXPECT_NEAR(above.threshold, 0.0085 * Ns + 0.3 * 1.02 * F_thr, 1e-9 * Ns);
  // It moves until the load falls to the (kinetic = static) threshold: (F - thr) / k.
  const double d = (1.02 * F_thr - above.threshold) / 50.0;
  EXPECT_NEAR(w.object(0).end0_S.x() - c.x(), d, 1e-6 * d);
  EXPECT_NEAR(w.object(0).end0_S.z(), 25e-9, 1e-15);  // still resting
  EXPECT_GT(w.version(), v);
  EXPECT_EQ(w.object(0).slip_events, 1u);
  EXPECT_EQ(w.object(0).mode, PushMode::kRolling);
}

TEST(ObjectWorld, ContactNearIsTheClosestObjectsGeometry) {
  const surface::HeightMap map = flat_map();
  Scene s;
  s.spheres.push_back(gold(1e-6, 1e-6));
  s.spheres.push_back(gold(1.2e-6, 1e-6, 10e-9));
  s.rods.push_back(tube(0.4e-6, 0.5e-6, 0.6e-6, 0.5e-6, 5e-9));
  ObjectWorld w(rested(s, map), map, rigid_rods());
  const Vec3 tip(1e-6 - 60e-9, 1e-6, 25e-9);
  const ObjectContact c = w.contact_near(tip);
  ASSERT_EQ(c.object, 0u);
  EXPECT_NEAR(c.gap, 60e-9 - 30e-9 - 25e-9, 1e-15);
  EXPECT_NEAR(c.normal_S.x(), -1.0, 1e-12);
  // Above the rod's axis at x = 0.5 um: the closest point is straight below.
  const ObjectContact r = w.contact_near(Vec3(0.5e-6, 0.5e-6, 5e-9 + 36e-9));
  ASSERT_EQ(r.object, 2u);
  EXPECT_NEAR(r.gap, 1e-9, 1e-15);
  EXPECT_NEAR(r.normal_S.z(), 1.0, 1e-12);
  EXPECT_EQ(w.contact_near(Vec3(1.6e-6, 1.6e-6, 30e-9)).object, kNoObject);
}

// A push into a row of touching spheres moves the next ones: no overlap.
TEST(ObjectWorld, PushedSpherePushesTheRowWithoutInterpenetration) {
  const surface::HeightMap map = flat_map();
  Scene s;
  for (int i = 0; i < 4; ++i) s.spheres.push_back(gold(0.8e-6 + 50e-9 * i, 1e-6));
  ObjectWorld w(rested(s, map), map, rigid_rods());
  const double x1 = w.object(1).end0_S.x(), x3 = w.object(3).end0_S.x();
  const Vec3 tip = tip_beside(w.object(0), w.object(0).end0_S, Vec3(-1.0, 0.0, 0.0));
  for (int k = 0; k < 5; ++k) w.push(0, Vec3(50e-9, 0.0, 0.0), tip + Vec3(1e-9 * k, 0.0, 0.0), 1e-6, 1e-3);
  EXPECT_NEAR(w.object(0).end0_S.x() - 0.8e-6, 5e-9, 1e-12);  // max_step 1 nm each
  EXPECT_GT(w.object(1).end0_S.x() - x1, 4.9e-9);
  EXPECT_GT(w.object(3).end0_S.x() - x3, 4.9e-9);
  EXPECT_GE(min_pair_gap(w), -1e-6 * 25e-9);
  EXPECT_GE(w.counters().neighbour_moves, 15u);
}

TEST(ObjectWorld, ObjectAtTheScanEdgeStaysInside) {
  const surface::HeightMap map = flat_map();
  Scene s;
  s.spheres.push_back(gold(2e-6 - 2e-9, 1e-6));
  ObjectWorld w(rested(s, map), map, rigid_rods());
  const Vec3 tip = tip_beside(w.object(0), w.object(0).end0_S, Vec3(-1.0, 0.0, 0.0));
  for (int k = 0; k < 10; ++k) w.push(0, Vec3(50e-9, 0.0, 0.0), tip, 1e-6, 1e-3);
  EXPECT_LE(w.object(0).end0_S.x(), 2e-6);
  EXPECT_NEAR(w.object(0).end0_S.x(), 2e-6, 1e-15);
  EXPECT_GE(w.counters().edge_clamps, 1u);
  EXPECT_EQ(w.object(0).mode, PushMode::kStuck);
}

// A.2: pushed at e = 0.3 L in +y, the rod turns counter-clockwise about the
// pivot at c = -P/(2f) on the far side: the pushed end goes +y, the far end -y.
TEST(ObjectWorld, RodPushedOffCentreTurnsAboutThePivot) {
  const surface::HeightMap map = flat_map();
  Scene s;
  s.rods.push_back(tube(0.40e-6, 0.5e-6, 0.55e-6, 0.5e-6, 5e-9));
  ObjectWorld w(rested(s, map), map, rigid_rods());
  const ObjectState before = w.object(0);
  const double L = before.length();
  const Vec3 at(0.475e-6 + 0.3 * L, 0.5e-6, 5e-9);
  const Vec3 tip = at + Vec3(0.0, -35e-9, 0.0);
  const double f = before.friction * (before.weight + before.adhesion);
  const double thr = rod_rotation_threshold(f, L, 0.3 * L);
  EXPECT_NEAR(thr / (f * L), std::sqrt(1.0 + 4 * 0.09) - 0.6, 1e-9);
  const PushReport below = w.push(0, Vec3(0.0, 0.95 * thr, 0.0), tip, 1e-6, 10.0);
  EXPECT_EQ(below.mode, PushMode::kStuck);
  const PushReport r = w.push(0, Vec3(0.0, 1.05 * thr, 0.0), tip, 1e-6, 1e3);
  ASSERT_EQ(r.mode, PushMode::kRotating);
  EXPECT_NEAR(r.threshold, thr, 1e-9 * thr);
  const ObjectState& after = w.object(0);
  EXPECT_GT(after.end1_S.y(), before.end1_S.y());
  EXPECT_LT(after.end0_S.y(), before.end0_S.y());
  EXPECT_NEAR(after.length(), L, 1e-9 * L);
  // The pivot, c = -P / (2 f) from the centre, stays put.
  const double c = rod_pivot(f, thr);
  const Vec3 pivot_before = before.centre_S() + c * Vec3(1.0, 0.0, 0.0);
  const Vec3 pivot_after = after.centre_S() + c * (after.end1_S - after.end0_S) / L;
  EXPECT_LT((pivot_after - pivot_before).norm(), 1e-3 * r.moved);
  EXPECT_GT(r.moved, 0.0);
}

// A.3: a central push past eps = P L r_o / (8 E I) > 6.3 % cuts the tube in
// two touching pieces; without a piece in reserve it is counted and stays whole.
TEST(ObjectWorld, RodBreaksPastTheBreakingStrainAndCountsExhaustedCapacity) {
  const surface::HeightMap map = flat_map();
  Scene s;
  s.rods.push_back(tube(0.40e-6, 0.5e-6, 0.90e-6, 0.5e-6, 5e-9));
  const Scene sc = rested(s, map);
  const Vec3 at(0.65e-6, 0.5e-6, 5e-9), tip = at + Vec3(0.0, -35e-9, 0.0);
  ObjectWorld w(sc, map, rigid_rods());
  const ObjectState& o = w.object(0);
  const double L = o.length();
  const double P_break = 0.063 * 8.0 * o.youngs_modulus * o.second_moment / (L * o.radius);
  const PushReport ok = w.push(0, Vec3(0.0, 0.9 * P_break, 0.0), tip, 1e-6, 10.0);
  EXPECT_FALSE(ok.broke);
  EXPECT_NEAR(ok.strain, 0.9 * 0.063, 1e-9);
  EXPECT_NEAR(w.object(0).peak_strain, 0.9 * 0.063, 1e-9);
  const PushReport br = w.push(0, Vec3(0.0, 1.1 * P_break, 0.0), tip, 1e-6, 10.0);
  EXPECT_TRUE(br.broke);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w.counters().breaks, 1u);
  EXPECT_EQ(w.object(0).mode, PushMode::kBroken);
  EXPECT_NEAR(w.object(0).length() + w.object(1).length(), L - 2 * o.radius, 1e-15);
  EXPECT_NEAR((w.object(1).end0_S - w.object(0).end1_S).norm(), 2 * o.radius, 1e-15);  // the caps touch
  ObjectWorldParameters none = rigid_rods();
  none.rod_piece_capacity = 0;
  ObjectWorld full(sc, map, none);
  const PushReport refused = full.push(0, Vec3(0.0, 1.1 * P_break, 0.0), tip, 1e-6, 10.0);
  EXPECT_FALSE(refused.broke);
  EXPECT_EQ(full.size(), 1u);
  EXPECT_EQ(full.counters().capacity_exhausted, 1u);
  EXPECT_NEAR(full.object(0).length(), L, 1e-15);
}

// A 234 nm, 5 nm tube on silicon: f = mu f_ad', f L^2 r_o / (E I) = 0.867.
// Pushed at e = 0.4 L just past its rotation threshold it turns, with the
// peak strain of the turning rod, M = f s^2 (pushing.hpp): 5.9 %, 0.54 of
// the 10.9 % of the 1.01 f L a push at its middle needs to move it. The
// breaking strain, 6.3 %, lies between: it turns whole where the middle push
// breaks it. At this arm the turning rod's strain is 1.12 times the central
// formula's for the same load.
TEST(ObjectWorld, RodPushedNearItsEndTurnsWholeWhereAMiddlePushBreaksIt) {
  const surface::HeightMap map = flat_map();
  Scene s;
  s.rods.push_back(tube(0.40e-6, 0.5e-6, 0.634e-6, 0.5e-6, 5e-9));
  const Scene sc = rested(s, map);
  ObjectWorld w(sc, map, rigid_rods());
  const ObjectState o = w.object(0);
  const double L = o.length(), f = o.friction * (o.weight + o.adhesion);
  const double e = 0.4 * L, P = 1.01 * rod_rotation_threshold(f, L, e);
  const double off = rod_push_peak_strain(P, L, e, o.radius, o.youngs_modulus, o.second_moment);
  const double mid = rod_peak_strain(1.01 * f * L, L, o.radius, o.youngs_modulus, o.second_moment);
  ASSERT_LT(off, o.breaking_strain);
  ASSERT_GT(mid, o.breaking_strain);
  const Vec3 centre = o.centre_S(), down(0.0, -35e-9, 0.0);
  const PushReport r = w.push(0, Vec3(0.0, P, 0.0), centre + Vec3(e, 0.0, 0.0) + down, 1e-6, 1e3);
  EXPECT_FALSE(r.broke);
  EXPECT_EQ(r.mode, PushMode::kRotating);
  EXPECT_EQ(w.size(), 1u);
  EXPECT_NEAR(r.strain, off, 1e-9 * off);
  EXPECT_NEAR(r.strain / rod_peak_strain(P, L, o.radius, o.youngs_modulus, o.second_moment), 1.122499, 1e-5);
  ObjectWorld m(sc, map, rigid_rods());
  const PushReport b = m.push(0, Vec3(0.0, 1.01 * f * L, 0.0), centre + down, 1e-6, 1e3);
  EXPECT_TRUE(b.broke);
  EXPECT_NEAR(b.strain, mid, 1e-9 * mid);
  EXPECT_EQ(m.size(), 2u);
}

// The same tube pushed at e = L/4 just past its threshold, 0.624 f L: the
// turning rod's peak strain, 3.2 %, is 0.47 of P L r_o / (8 E I) = 6.8 %,
// past the breaking 6.3 %. It turns whole; the same load at its middle
// breaks it.
TEST(ObjectWorld, RodPushedAtAQuarterTurnsWholeUnderALoadThatBreaksItAtTheMiddle) {
  const surface::HeightMap map = flat_map();
  Scene s;
  s.rods.push_back(tube(0.40e-6, 0.5e-6, 0.634e-6, 0.5e-6, 5e-9));
  const Scene sc = rested(s, map);
  ObjectWorld w(sc, map, rigid_rods());
  const ObjectState o = w.object(0);
  const double L = o.length(), f = o.friction * (o.weight + o.adhesion);
  const double e = 0.25 * L, P = 1.01 * rod_rotation_threshold(f, L, e);
  const double central = rod_peak_strain(P, L, o.radius, o.youngs_modulus, o.second_moment);
  ASSERT_GT(central, o.breaking_strain);
  const Vec3 centre = o.centre_S(), down(0.0, -35e-9, 0.0);
  const PushReport r = w.push(0, Vec3(0.0, P, 0.0), centre + Vec3(e, 0.0, 0.0) + down, 1e-6, 1e3);
  EXPECT_FALSE(r.broke);
  EXPECT_EQ(r.mode, PushMode::kRotating);
  EXPECT_NEAR(r.strain / central, 2.0 * std::pow(1.5 - std::sqrt(1.25), 2) / (std::sqrt(1.25) - 0.5), 1e-6);
  EXPECT_LT(r.strain, o.breaking_strain);
  ObjectWorld m(sc, map, rigid_rods());
  const PushReport b = m.push(0, Vec3(0.0, P, 0.0), centre + down, 1e-6, 1e3);
  EXPECT_TRUE(b.broke);
  EXPECT_NEAR(b.strain, central, 1e-9 * central);
}

TEST(ObjectWorld, SnapshotCopiesTheObjects) {
  const surface::HeightMap map = flat_map();
  Scene s;
  s.spheres.push_back(gold(1e-6, 1e-6));
  s.rods.push_back(tube(0.4e-6, 0.5e-6, 0.6e-6, 0.5e-6, 5e-9));
  const ObjectWorld w(rested(s, map), map, rigid_rods());
  std::vector<ObjectSnapshotEntry> out(1);
  EXPECT_EQ(w.snapshot(out), 1u);
  out.resize(4);
  ASSERT_EQ(w.snapshot(out), 2u);
  EXPECT_EQ(out[1].kind, ObjectKind::kRod);
  EXPECT_EQ(out[1].end1_S, w.object(1).end1_S);
  EXPECT_DOUBLE_EQ(out[0].radius, 25e-9);
}

// contact_near finds, through the grid, the object a brute-force scan of
// every object finds nearest the tip (random scenes, fixed seed).
TEST(ObjectWorld, ContactNearMatchesABruteForceScan) {
  const surface::HeightMap map = flat_map();
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0.05e-6, 1.95e-6), ur(5e-9, 20e-9), ua(0.0, std::numbers::pi);
  Scene s;
  for (int i = 0; i < 600; ++i) s.spheres.push_back(gold(u(rng), u(rng), ur(rng)));
  for (int i = 0; i < 60; ++i) {
    const double x = u(rng), y = u(rng), a = ua(rng), h = 40e-9;
    s.rods.push_back(tube(std::clamp(x - h * std::cos(a), 0.0, 2e-6), std::clamp(y - h * std::sin(a), 0.0, 2e-6),
                          std::clamp(x + h * std::cos(a), 0.0, 2e-6), std::clamp(y + h * std::sin(a), 0.0, 2e-6),
                          3e-9));
  }
  // Overlaps do not matter here: lower every object without rest_on's check.
  for (Sphere& o : s.spheres) o.centre_S.z() = o.radius;
  for (Rod& o : s.rods) o.end0_S.z() = o.end1_S.z() = o.radius;
  const ObjectWorld w(s, map, rigid_rods());
  int found = 0;
  for (int q = 0; q < 2000; ++q) {
    const Vec3 tip(u(rng), u(rng), 30e-9 + ur(rng));
    const ObjectContact c = w.contact_near(tip);
    std::uint32_t best = kNoObject;
    double best_gap = w.parameters().search_range;
    for (std::size_t i = 0; i < w.size(); ++i) {
      const ObjectState& o = w.object(i);
      const Vec3 ax = o.end1_S - o.end0_S;
      const double t = ax.squaredNorm() > 0.0 ? std::clamp((tip - o.end0_S).dot(ax) / ax.squaredNorm(), 0.0, 1.0) : 0.0;
      const double gap = (tip - (o.end0_S + t * ax)).norm() - 30e-9 - o.radius;
      if (gap <= best_gap) {
        best_gap = gap;
        best = static_cast<std::uint32_t>(i);
      }
    }
    ASSERT_EQ(c.object, best) << q;
    if (best != kNoObject) {
      EXPECT_NEAR(c.gap, best_gap, 1e-15);
      ++found;
    }
  }
  EXPECT_GT(found, 200);  // the queries hit objects often enough to mean something
}

// A rod pushed at mid-length below its sliding threshold f L stays; past it,
// it translates along the push (bending mode, A.3) and pushes a sphere in
// its way out of it.
TEST(ObjectWorld, RodPushedAtMidLengthTranslatesAndPushesASphere) {
  const surface::HeightMap map = flat_map();
  Scene s;
  s.rods.push_back(tube(0.40e-6, 0.5e-6, 0.50e-6, 0.5e-6, 5e-9));
  // A 10 nm sphere touching the rod on the far (+y) side: lateral distance
  // 2 sqrt(r1 r2) between the resting axes.
  s.spheres.push_back(gold(0.45e-6, 0.5e-6 + 2.0 * std::sqrt(5e-9 * 10e-9), 10e-9));
  ObjectWorld w(rested(s, map), map, rigid_rods());
  const ObjectState& rod = w.object(1);
  ASSERT_EQ(rod.kind, ObjectKind::kRod);
  const double f = rod.friction * (rod.weight + rod.adhesion), L = rod.length();
  const Vec3 tip(0.45e-6, 0.5e-6 - 35e-9, 5e-9);
  EXPECT_EQ(w.push(1, Vec3(0.0, 0.99 * f * L, 0.0), tip, 1e-6, 1e3).mode, PushMode::kStuck);
  const double y0 = rod.end0_S.y(), sy0 = w.object(0).end0_S.y();
  const PushReport r = w.push(1, Vec3(0.0, 1.01 * f * L, 0.0), tip, 1e-6, 1e3);
  ASSERT_EQ(r.mode, PushMode::kBending);
  const double d = (0.01 * f * L) / 1e3;
  EXPECT_NEAR(w.object(1).end0_S.y() - y0, d, 1e-6 * d);
  EXPECT_NEAR(w.object(1).end1_S.y() - y0, d, 1e-6 * d);
  EXPECT_GT(w.object(0).end0_S.y() - sy0, 0.9 * d);
  const ObjectState& a = w.object(0);
  const ObjectState& b = w.object(1);
  const Vec3 ax = b.end1_S - b.end0_S;
  const double t = std::clamp((a.end0_S - b.end0_S).dot(ax) / ax.squaredNorm(), 0.0, 1.0);
  EXPECT_GE((a.end0_S - (b.end0_S + t * ax)).norm() - a.radius - b.radius, -1e-6 * a.radius);
}

// With a critical rolling distance of a whole radius, rolling costs more than
// sliding: the sphere slides at mu_s N_s (gold: 0.35).
TEST(ObjectWorld, SphereSlidesWhenRollingCostsMore) {
  const surface::HeightMap map = flat_map();
  Scene s;
  s.spheres.push_back(gold(1e-6, 1e-6));
  ObjectWorldParameters p;
  p.rolling_distance_per_radius = 1.0;
  ObjectWorld w(rested(s, map), map, p);
  const ObjectState& o = w.object(0);
  const double Ns = o.weight + o.adhesion;
  const Vec3 tip = tip_beside(o, o.end0_S, Vec3(0.0, 1.0, 0.0));
  EXPECT_EQ(w.push(0, Vec3(0.0, -0.99 * 0.35 * Ns, 0.0), tip, 1e-6, 50.0).mode, PushMode::kStuck);
  const PushReport r = w.push(0, Vec3(0.0, -1.01 * 0.35 * Ns, 0.0), tip, 1e-6, 50.0);
  EXPECT_EQ(r.mode, PushMode::kSliding);
  EXPECT_NEAR(r.threshold, 0.35 * Ns, 1e-9 * Ns);
  EXPECT_LT(w.object(0).end0_S.y(), 1e-6);  // along the push, -y
  EXPECT_EQ(w.counters().moves, 1u);
  EXPECT_EQ(w.counters().pushes, 2u);
}

}  // namespace
}  // namespace telenano::objects
