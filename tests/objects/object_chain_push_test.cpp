#include <cmath>

#include <gtest/gtest.h>

#include "rod_chain.hpp"
#include "telenano/objects/object_world.hpp"
#include "telenano/physics/materials.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::objects {
namespace {

// A flat substrate at z = 0 over 2 um x 2 um, 10 nm pixels.
surface::HeightMap flat_wafer() { return surface::make_height_map(200, 200, 2e-6, 2e-6); }

// A 500 nm nanotube along x at y = 1 um; r = 16 nm (push-rod's).
Scene tube_scene(const surface::HeightMap& map, double r = 16e-9) {
  Scene s;
  Rod o;
  o.end0_S = Vec3(0.75e-6, 1e-6, 0.0);
  o.end1_S = Vec3(1.25e-6, 1e-6, 0.0);
  o.radius = r;
  o.material = "cnt";
  s.rods.push_back(o);
  rest_on(s, map, "test");
  return s;
}

// The tip centre touching segment `id` from -y at x, and the load on it.
Vec3 tip_at(const ObjectWorld& w, std::uint32_t id, double x) {
  const ObjectState& o = w.object(id);
  const double y = o.end0_S.y() + (o.end1_S.y() - o.end0_S.y()) * (x - o.end0_S.x()) / (o.end1_S.x() - o.end0_S.x());
  return Vec3(x, y - (30e-9 + o.radius) * std::cos(0.3), o.end0_S.z() + (30e-9 + o.radius) * std::sin(0.3));
}

// The segment the point x lies over, and the chain's largest joint strain now.
std::uint32_t segment_at(const ObjectWorld& w, double x) {
  for (std::uint32_t i = 0; i < w.size(); ++i)
    if (w.object(i).end0_S.x() <= x && x <= w.object(i).end1_S.x()) return i;
  return 0;
}

double largest_turn(const ObjectWorld& w) {
  double t = 0.0;
  for (std::uint32_t i = 0; i < w.size(); ++i) {
    const ObjectState& o = w.object(i);
    if (o.chain_next == kNoObject) continue;
    const ObjectState& b = w.object(o.chain_next);
    const Vec3 a = o.end1_S - o.end0_S, c = b.end1_S - b.end0_S;
    t = std::max(t, std::abs(std::atan2(a.x() * c.y() - a.y() * c.x(), a.x() * c.x() + a.y() * c.y())));
  }
  return t;
}

// Pushes at x along +y in 1 nm steps, `steps` times, with a load far past
// what the chain holds (the travel given, as the slave gives it).
void push_along_y(ObjectWorld& w, double x, int steps) {
  for (int i = 0; i < steps; ++i) {
    const std::uint32_t id = segment_at(w, x);
    w.push_by(id, Vec3(0.0, 1e-6, 0.0), tip_at(w, id, x), 1e-9);
  }
}

TEST(ObjectChainPush, ARodLongerThanASegmentIsAJoinedChainOfEqualSegments) {
  const surface::HeightMap map = flat_wafer();
  const ObjectWorld w(tube_scene(map), map, ObjectWorldParameters{});
  ASSERT_EQ(w.size(), 10u);  // 500 nm / 50 nm
  for (std::uint32_t i = 0; i < 10; ++i) {
    const ObjectState& o = w.object(i);
    EXPECT_NEAR(o.rest_length, 50e-9, 1e-18);
    EXPECT_EQ(o.chain_prev, i == 0 ? kNoObject : i - 1);
    EXPECT_EQ(o.chain_next, i == 9 ? kNoObject : i + 1);
    EXPECT_EQ(o.chain, 0u);
    if (i > 0) {
      EXPECT_EQ(o.end0_S, w.object(i - 1).end1_S);
    }
  }
  ObjectWorldParameters rigid;
  rigid.rod_segment_length = 0.0;
  EXPECT_EQ(ObjectWorld(tube_scene(map), map, rigid).size(), 1u);
}

TEST(ObjectChainPush, BelowWhatItsPushedSegmentHoldsTheChainStays) {
  const surface::HeightMap map = flat_wafer();
  ObjectWorld w(tube_scene(map), map, ObjectWorldParameters{});
  const Vec3 tip = tip_at(w, 4, 0.99e-6);
  const PushReport& a = w.assess(4, Vec3(0.0, 1e-12, 0.0), tip);
  ASSERT_GT(a.threshold, 0.0);
  // Straight, unloaded: its two nodes' friction, mu f' l (the push's share at each node).
  const ObjectState& o = w.object(4);
  const double fpl = o.friction * (o.weight + o.adhesion);
  EXPECT_GT(a.threshold, 0.5 * fpl * 50e-9);
  EXPECT_LT(a.threshold, 2.0 * fpl * 50e-9);
  const Vec3 before = w.object(4).end0_S;
  EXPECT_EQ(w.push_by(4, Vec3(0.0, 0.9 * a.threshold, 0.0), tip, 1e-9).mode, PushMode::kStuck);
  EXPECT_EQ(w.object(4).end0_S, before);
}

TEST(ObjectChainPush, AMiddlePushBendsItAndTheBendStaysAfterTheTipLeaves) {
  const surface::HeightMap map = flat_wafer();
  ObjectWorldParameters p;
  ObjectWorld w(tube_scene(map), map, p);
  // 40 nm: well before it breaks (the next test).
  const double end0_y = w.object(0).end0_S.y();
  push_along_y(w, 1.0e-6, 40);
  const double bent = largest_turn(w);
  EXPECT_GT(bent, 0.01) << "bent at the push";
  EXPECT_EQ(w.counters().breaks, 0u);
  EXPECT_EQ(w.last_push().mode, PushMode::kBending);
  // The ends lag the middle: a bend, not a translation.
  const double mid_y = w.object(segment_at(w, 1.0e-6)).end1_S.y();
  EXPECT_LT(w.object(0).end0_S.y() - end0_y, 0.8 * (mid_y - end0_y));
  for (int i = 0; i < 20; ++i) w.settle();  // the tip gone
  EXPECT_GT(largest_turn(w), 0.5 * bent) << "friction holds the bend (Falvo et al. 1997)";
  // Each segment keeps its length: the tube does not stretch.
  for (std::uint32_t i = 0; i < w.size(); ++i) EXPECT_NEAR(w.object(i).length(), 50e-9, 1e-11);
}

TEST(ObjectChainPush, PastTheBreakingStrainItBreaksAtAJointIntoTwoChains) {
  const surface::HeightMap map = flat_wafer();
  ObjectWorld w(tube_scene(map), map, ObjectWorldParameters{});
  ASSERT_GT(w.object(0).breaking_strain, 0.0);
  for (int i = 0; i < 400 && w.counters().breaks == 0; ++i) push_along_y(w, 1.0e-6, 1);
  ASSERT_EQ(w.counters().breaks, 1u);
  std::size_t heads = 0;
  for (std::uint32_t i = 0; i < w.size(); ++i) heads += w.object(i).chain_prev == kNoObject ? 1 : 0;
  EXPECT_EQ(heads, 2u) << "two pieces";
  double peak = 0.0;
  for (std::uint32_t i = 0; i < w.size(); ++i) peak = std::max(peak, w.object(i).peak_strain);
  EXPECT_GT(peak, w.object(0).breaking_strain);
  EXPECT_EQ(w.size(), 10u) << "a chain breaks at a joint: no new object";
}

TEST(ObjectChainPush, AnEndPushTurnsAStiffShortTubeNearlyStraight) {
  // 100 nm of a 16 nm tube: EI / (f' L^3) is large, so it turns as the rigid rod does (A.2).
  const surface::HeightMap map = flat_wafer();
  Scene s;
  Rod o;
  o.end0_S = Vec3(0.95e-6, 1e-6, 0.0);
  o.end1_S = Vec3(1.05e-6, 1e-6, 0.0);
  o.radius = 16e-9;
  o.material = "cnt";
  s.rods.push_back(o);
  rest_on(s, map, "test");
  ObjectWorldParameters p;
  p.rod_segment_length = 25e-9;
  ObjectWorld w(s, map, p);
  ASSERT_EQ(w.size(), 4u);
  for (int i = 0; i < 30; ++i) {
    const std::uint32_t id = segment_at(w, 1.04e-6);
    w.push_by(id, Vec3(0.0, 1e-6, 0.0), tip_at(w, id, 1.04e-6), 1e-9);
  }
  EXPECT_LT(largest_turn(w), 0.01);
  EXPECT_LT(w.object(0).end0_S.y(), 1e-6) << "the far end went back: it turned about a pivot";
  EXPECT_EQ(w.last_push().mode, PushMode::kRotating);
}

}  // namespace
}  // namespace telenano::objects

namespace telenano::objects {
namespace {

// Three joined 40 nm rods of a 30 nm tube with a 5 nm kink at the first joint, rested.
Scene kinked_tube(const surface::HeightMap& map) {
  Scene s;
  for (int k = 0; k < 3; ++k) {
    Rod o;
    o.end0_S = Vec3(0.8e-6 + 40e-9 * k, 1e-6 + (k == 2 ? 5e-9 : 0.0), 0.0);
    o.end1_S = Vec3(0.8e-6 + 40e-9 * (k + 1), 1e-6 + (k >= 1 ? 5e-9 : 0.0), 0.0);
    o.radius = 15e-9;
    o.material = "cnt";
    o.joined = k > 0;
    s.rods.push_back(o);
  }
  rest_on(s, map, "test");
  return s;
}

TEST(ObjectChainPush, JoinedRodsOfASceneAreOneChainAsSaved) {
  const surface::HeightMap map = flat_wafer();
  const Scene s = kinked_tube(map);
  const ObjectWorld w(s, map, ObjectWorldParameters{});
  ASSERT_EQ(w.size(), 3u) << "a joined rod is one segment, not split again";
  EXPECT_EQ(w.object(0).chain_next, 1u);
  EXPECT_EQ(w.object(1).chain_prev, 0u);
  EXPECT_EQ(w.object(2).chain_prev, 1u);
  EXPECT_EQ(w.object(2).chain, w.object(0).chain);
}

TEST(ObjectChainPush, ATubeLoadedBentFurtherThanFrictionHoldsSpringsBackAtSetup) {
  // A 5 nm kink over 40 nm segments of a 30 nm tube: EI theta / l^2 is some
  // micronewtons, friction holds tens of nanonewtons.
  const surface::HeightMap map = flat_wafer();
  const Scene s = kinked_tube(map);
  const auto turn_at_1 = [](const Vec3& a0, const Vec3& a1, const Vec3& b1) {
    const Vec3 a = a1 - a0, b = b1 - a1;
    return std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y()));
  };
  const double loaded = turn_at_1(s.rods[0].end0_S, s.rods[0].end1_S, s.rods[1].end1_S);
  const ObjectWorld w(s, map, ObjectWorldParameters{});
  const double rested = turn_at_1(w.object(0).end0_S, w.object(0).end1_S, w.object(1).end1_S);
  EXPECT_LT(rested, 0.5 * loaded);
  EXPECT_EQ(w.version(), 0u) << "the rested tube is the start state";
  EXPECT_TRUE(w.changes().empty());
  for (std::uint32_t i = 0; i < 3; ++i) EXPECT_NEAR(w.object(i).length(), w.object(i).rest_length, 1e-11) << i;
}

}  // namespace
}  // namespace telenano::objects
