#include "rod_chain.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace telenano::objects::chain {
namespace {

// A straight chain along x of n segments of `seg` [m], each node holding
// `fpl` [N/m] of friction over its share of the length.
Chain straight(std::size_t n, double seg, double EI, double fpl) {
  Chain c;
  c.segments = n;
  for (std::size_t k = 0; k <= n; ++k) {
    c.x[k] = Vec2(static_cast<double>(k) * seg, 0.0);
    c.hold[k] = fpl * seg * ((k == 0 || k == n) ? 0.5 : 1.0);
  }
  for (std::size_t s = 0; s < n; ++s) c.rest[s] = seg;
  c.bending_stiffness = EI;
  c.axial_stiffness = 8e-4;  // E A of a 16 nm tube of 1 TPa [N]
  return c;
}

// Every node's elastic force within what it holds (the solve's own balance, the tip gone).
void expect_balanced(const Chain& c) {
  for (std::size_t k = 0; k <= c.segments; ++k)
    EXPECT_LE(elastic_force(c, k).norm(), c.hold[k] * 1.02 + 1e-15) << "node " << k;
}

TEST(RodChain, AStraightChainFeelsNoForceAndDoesNotMove) {
  Chain c = straight(10, 50e-9, 5e-20, 0.8);
  for (std::size_t k = 0; k <= 10; ++k) EXPECT_LT(elastic_force(c, k).norm(), 1e-18);
  const RelaxReport r = relax(c, nullptr, 4);
  EXPECT_EQ(r.moved, 0u);
  EXPECT_EQ(c.x[10], Vec2(500e-9, 0.0));
}

TEST(RodChain, ATurnGivesTheBendingMomentOfTheBeam) {
  // Joint 1 turned by theta: the moment EI theta / l on the lever l gives the
  // force on the far node, EI theta / l^2.
  Chain c = straight(2, 50e-9, 5e-20, 0.0);
  const double theta = 0.01;
  c.x[2] = c.x[1] + 50e-9 * Vec2(std::cos(theta), std::sin(theta));
  EXPECT_NEAR(turn(c, 1), theta, 1e-12);
  EXPECT_NEAR(joint_strain(c, 1, 16e-9), 16e-9 * theta / 50e-9, 1e-12);
  EXPECT_NEAR(elastic_force(c, 2).norm(), 5e-20 * theta / (50e-9 * 50e-9), 1e-3 * 5e-20 * theta / 2.5e-15);
}

TEST(RodChain, AStiffChainPushedAtItsEndTurnsNearlyStraight) {
  // EI / (fpl L^3) = 1e-17 / (0.8 * 1.25e-19) = 100: far stiffer than the
  // friction can bend over its length.
  Chain c = straight(10, 50e-9, 1e-17, 0.8);
  Push p{9, 0.8, Vec2(0.0, 1.0), 0.0};  // 0.4 L from the centre (A.2's table)
  for (int i = 0; i < 50; ++i) {        // 50 nm in 1 nm steps
    p.target += 1e-9;
    relax(c, &p, 3);
  }
  EXPECT_NEAR(pushed_coordinate(c, p), 50e-9, 1e-12);
  relax(c, nullptr, 12);
  expect_balanced(c);
  double max_turn = 0.0;
  for (std::size_t i = 1; i < 10; ++i) max_turn = std::max(max_turn, std::abs(turn(c, i)));
  EXPECT_LT(max_turn, 1e-3) << "a stiff rod stays straight";
  // It turned about a point on the far half (A.2): the far end moved the other way.
  EXPECT_LT(c.x[0].y(), 0.0);
  EXPECT_GT(c.x[10].y(), 40e-9);
  EXPECT_NEAR((c.x[10] - c.x[0]).norm(), 500e-9, 1e-10) << "inextensible";
}

TEST(RodChain, AFlexibleChainPushedAtItsMiddleBendsThereAndTheBendStaysWhenTheTipLeaves) {
  // EI / (fpl l^3) small: the friction holds the ends while the middle bends (Falvo 1997).
  Chain c = straight(10, 50e-9, 5e-21, 0.8);
  Push p{5, 0.0, Vec2(0.0, 1.0), 0.0};
  for (int i = 0; i < 60; ++i) {
    p.target += 1e-9;
    relax(c, &p, 3);
  }
  EXPECT_GT(std::abs(turn(c, 5)), 0.05) << "bent at the push";
  EXPECT_LT(std::abs(c.x[0].y()), 5e-9) << "the ends held";
  EXPECT_LT(std::abs(c.x[10].y()), 5e-9);
  const double bent = turn(c, 5);
  relax(c, nullptr, 6);  // the tip leaves
  expect_balanced(c);
  EXPECT_GT(std::abs(turn(c, 5)), 0.5 * std::abs(bent)) << "friction keeps most of the bend";
}

}  // namespace
}  // namespace telenano::objects::chain
