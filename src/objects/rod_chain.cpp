// The rod chain's quasi-static equilibrium (docs/objects.md, "Bending rods").
#include "rod_chain.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace telenano::objects::chain {
namespace {

constexpr std::size_t kMaxDof = 2 * kMaxNodes;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;

// A free node that moves less than this in a solve stays where it is [m]:
// far below any push step, far above the solve's round-off.
constexpr double kStuckMove = 1e-16;
// Reweighted least squares passes per Newton step, at most [-], and the
// relative change of the moves that ends them sooner.
constexpr int kReweights = 24;
constexpr double kConverged = 1e-6;

Vec2 perp(const Vec2& v) noexcept { return Vec2(-v.y(), v.x()); }

double mean_rest(const Chain& c, std::size_t i) noexcept { return 0.5 * (c.rest[i - 1] + c.rest[i]); }

// d theta_i / d x for the three nodes of joint i (i - 1, i, i + 1).
void turn_gradient(const Chain& c, std::size_t i, Vec2 g[3]) noexcept {
  const Vec2 a = c.x[i] - c.x[i - 1], b = c.x[i + 1] - c.x[i];
  const Vec2 ga = perp(a) / a.squaredNorm(), gb = perp(b) / b.squaredNorm();
  g[0] = ga;
  g[1] = -ga - gb;
  g[2] = gb;
}

double bend_stiffness(const Chain& c, std::size_t i) noexcept { return c.bending_stiffness / mean_rest(c, i); }
double stretch_stiffness(const Chain& c, std::size_t s) noexcept { return c.axial_stiffness / c.rest[s]; }

// The energy linearised about the nodes: H d = rhs for the increment d.
void assemble(const Chain& c, Matrix& H, Vector& rhs) noexcept {
  const std::size_t n = c.segments, dof = 2 * (n + 1);
  H.setZero(static_cast<Eigen::Index>(dof), static_cast<Eigen::Index>(dof));
  rhs.setZero(static_cast<Eigen::Index>(dof));
  const auto add = [&](const std::size_t* nodes, const Vec2* g, std::size_t count, double k, double residual) {
    for (std::size_t p = 0; p < count; ++p) {
      const auto ip = static_cast<Eigen::Index>(2 * nodes[p]);
      rhs.segment<2>(ip) -= k * residual * g[p];
      for (std::size_t q = 0; q < count; ++q) {
        const auto iq = static_cast<Eigen::Index>(2 * nodes[q]);
        H.block<2, 2>(ip, iq) += k * g[p] * g[q].transpose();
      }
    }
  };
  for (std::size_t s = 0; s < n; ++s) {
    const Vec2 e = c.x[s + 1] - c.x[s];
    const double L = e.norm();
    const Vec2 u = L > 0.0 ? Vec2(e / L) : Vec2(1.0, 0.0);
    const std::size_t nodes[2] = {s, s + 1};
    const Vec2 g[2] = {-u, u};
    add(nodes, g, 2, stretch_stiffness(c, s), L - c.rest[s]);
  }
  for (std::size_t i = 1; i < n; ++i) {
    const std::size_t nodes[3] = {i - 1, i, i + 1};
    Vec2 g[3];
    turn_gradient(c, i, g);
    add(nodes, g, 3, bend_stiffness(c, i), turn(c, i));
  }
}

bool all_held(const Chain& c) noexcept {
  for (std::size_t k = 0; k <= c.segments; ++k)
    if (elastic_force(c, k).norm() > c.hold[k]) return false;
  return true;
}

// Where the push has carried its point to within this [m], it is done.
constexpr double kPushReached = 1e-13;

}  // namespace

double turn(const Chain& c, std::size_t i) noexcept {
  const Vec2 a = c.x[i] - c.x[i - 1], b = c.x[i + 1] - c.x[i];
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

double joint_strain(const Chain& c, std::size_t i, double outer_radius) noexcept {
  return outer_radius * std::abs(turn(c, i)) / mean_rest(c, i);
}

Vec2 elastic_force(const Chain& c, std::size_t k) noexcept {
  const std::size_t n = c.segments;
  Vec2 f = Vec2::Zero();
  for (std::size_t s = (k > 0 ? k - 1 : 0); s <= std::min(k, n - 1); ++s) {
    const Vec2 e = c.x[s + 1] - c.x[s];
    const double L = e.norm();
    if (!(L > 0.0)) continue;
    const Vec2 dL = (s == k ? -1.0 : 1.0) * e / L;  // dL/dx_k
    f -= stretch_stiffness(c, s) * (L - c.rest[s]) * dL;
  }
  for (std::size_t i = std::max<std::size_t>(1, k > 0 ? k - 1 : 0); i <= std::min(k + 1, n - 1); ++i) {
    Vec2 g[3];
    turn_gradient(c, i, g);
    f -= bend_stiffness(c, i) * turn(c, i) * g[k + 1 - i];
  }
  return f;
}

double pushed_coordinate(const Chain& c, const Push& p) noexcept {
  return ((1.0 - p.t) * c.x[p.segment] + p.t * c.x[p.segment + 1]).dot(p.dir);
}

RelaxReport relax(Chain& c, const Push* push, int newton_steps) noexcept {
  RelaxReport report;
  const std::size_t n = c.segments;
  if (n == 0 || n > kMaxSegments || (push != nullptr && push->segment >= n)) return report;
  const auto dof = static_cast<Eigen::Index>(2 * (n + 1));
  // The push's spring: stiffer than any segment's stretching, so that the
  // pushed point reaches its target to well under a picometre.
  double k_push = 0.0;
  for (std::size_t s = 0; s < n; ++s) k_push = std::max(k_push, 10.0 * stretch_stiffness(c, s));
  Matrix H, A;
  Vector rhs, d, d_prev;
  std::array<bool, kMaxNodes> stuck{};
  for (int step = 0; step < newton_steps; ++step) {
    const double short_of = push ? push->target - pushed_coordinate(c, *push) : 0.0;
    if (std::abs(short_of) <= kPushReached && all_held(c)) break;
    assemble(c, H, rhs);
    if (push) {
      const std::size_t nodes[2] = {push->segment, push->segment + 1};
      const Vec2 g[2] = {(1.0 - push->t) * push->dir, push->t * push->dir};
      for (std::size_t p = 0; p < 2; ++p) {
        const auto ip = static_cast<Eigen::Index>(2 * nodes[p]);
        rhs.segment<2>(ip) += k_push * short_of * g[p];
        for (std::size_t q = 0; q < 2; ++q)
          H.block<2, 2>(ip, static_cast<Eigen::Index>(2 * nodes[q])) += k_push * g[p] * g[q].transpose();
      }
    }
    stuck.fill(false);
    d_prev.setConstant(dof, 1e-9);  // the first weights as if each node slid 1 nm
    // Friction's dissipation sum_k hold_k |d_k|, reweighted: w_k = hold_k / |d_k|.
    for (int pass = 0; pass <= kReweights; ++pass) {
      A = H;
      Vector b = rhs;
      for (std::size_t k = 0; k <= n; ++k) {
        const auto i = static_cast<Eigen::Index>(2 * k);
        if (stuck[k]) {
          A.middleRows<2>(i).setZero();
          A.middleCols<2>(i).setZero();
          A.block<2, 2>(i, i).setIdentity();
          b.segment<2>(i).setZero();
          continue;
        }
        const double w = c.hold[k] / std::max(d_prev.segment<2>(i).norm(), kStuckMove);
        A.block<2, 2>(i, i) += w * Eigen::Matrix2d::Identity();
      }
      Eigen::LLT<Matrix> llt(A);  // A is positive definite: H >= 0, w > 0 on the free nodes
      d = llt.solve(b);
      if (!d.allFinite()) return report;
      if (pass == kReweights) break;
      // Converged weights end the reweighting early (to 1e-6 of the largest move).
      if (pass >= 3 && pass < kReweights - 1 &&
          (d - d_prev).lpNorm<Eigen::Infinity>() <= kConverged * d.lpNorm<Eigen::Infinity>())
        pass = kReweights - 1;
      // The last pass: nodes that barely move are held still, the rest solved again.
      if (pass == kReweights - 1) {
        for (std::size_t k = 0; k <= n; ++k)
          if (d.segment<2>(static_cast<Eigen::Index>(2 * k)).norm() < kStuckMove) stuck[k] = true;
      }
      d_prev = d;
    }
    for (std::size_t k = 0; k <= n; ++k) {
      if (stuck[k]) continue;
      const Vec2 move = d.segment<2>(static_cast<Eigen::Index>(2 * k));
      c.x[k] += move;
      report.largest_move = std::max(report.largest_move, move.norm());
      ++report.moved;
    }
  }
  return report;
}

}  // namespace telenano::objects::chain
