#include "telenano/net/object_table.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace telenano::net {
namespace {

objects::Scene two_objects() {
  objects::Scene s;
  s.spheres.push_back({Vec3(1e-6, 2e-6, 25e-9), 25e-9, "gold"});
  s.rods.push_back({Vec3(3e-6, 3e-6, 1e-9), Vec3(3.5e-6, 3e-6, 1e-9), 1e-9, "cnt"});
  return s;
}

TEST(ObjectTable, TheStationsMessagesBuildItsSceneAgain) {
  const std::vector<ObjectStateMessage> ms = object_states(two_objects(), 9);
  ASSERT_EQ(ms.size(), 2u);
  EXPECT_EQ(ms[0].id, 0u);
  EXPECT_EQ(ms[0].kind, ObjectKind::kSphere);
  EXPECT_EQ(ms[1].id, 1u);
  EXPECT_EQ(ms[1].kind, ObjectKind::kRod);
  EXPECT_STREQ(ms[1].header.frame_id, "sample");
  ObjectTable t;
  for (const auto& m : ms) EXPECT_TRUE(t.apply(m));
  const objects::Scene back = t.scene();
  ASSERT_EQ(back.spheres.size(), 1u);
  ASSERT_EQ(back.rods.size(), 1u);
  EXPECT_EQ(back.spheres[0].centre_S, two_objects().spheres[0].centre_S);
  EXPECT_EQ(back.rods[0].end1_S, two_objects().rods[0].end1_S);
  EXPECT_EQ(back.rods[0].material, "cnt");
  EXPECT_EQ(t.session(), 9u);

  // A change replaces the object; a removal deletes it.
  ObjectStateMessage moved = ms[0];
  moved.end0_S.x() += 10e-9;
  moved.end1_S = moved.end0_S;
  moved.version = 2;
  EXPECT_TRUE(t.apply(moved));
  EXPECT_EQ(t.scene().spheres[0].centre_S.x(), 1e-6 + 10e-9);
  ObjectStateMessage gone = ms[1];
  gone.present = false;
  EXPECT_TRUE(t.apply(gone));
  EXPECT_EQ(t.size(), 1u);
  EXPECT_TRUE(t.scene().rods.empty());
  EXPECT_EQ(t.changes(), 4u);
}

TEST(ObjectTable, MalformedStatesAreCountedAndANewSessionStartsOver) {
  ObjectTable t;
  ObjectStateMessage m = object_states(two_objects(), 5)[0];
  ASSERT_TRUE(t.apply(m));
  using Damage = void (*)(ObjectStateMessage&);
  for (Damage bad : {+[](ObjectStateMessage& x) { x.radius = 0.0; }, +[](ObjectStateMessage& x) { x.radius = NAN; },
                     +[](ObjectStateMessage& x) { x.end0_S.y() = INFINITY; },
                     +[](ObjectStateMessage& x) { x.kind = static_cast<ObjectKind>(7); }}) {
    ObjectStateMessage b = m;
    bad(b);
    EXPECT_FALSE(t.apply(b));
  }
  EXPECT_EQ(t.malformed(), 4u);
  EXPECT_EQ(t.scene().spheres[0].radius, 25e-9) << "nothing changed";
  ObjectStateMessage other = object_states(two_objects(), 6)[1];  // a restarted station's rod
  EXPECT_TRUE(t.apply(other));
  EXPECT_EQ(t.session(), 6u);
  EXPECT_EQ(t.size(), 1u) << "the old session's sphere is gone";
  EXPECT_EQ(t.scene().rods.size(), 1u);
}

}  // namespace
}  // namespace telenano::net
