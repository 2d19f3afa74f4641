#include "telenano/deformation/surface_deformer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/deformation/elastic_reference.hpp"

namespace telenano::deformation {
namespace {

struct IndexRange {
  std::size_t lo = 0;
  std::size_t count = 0;  // 0: empty
};

// Pixel indices whose centres lie in the continuous index interval [lo, hi],
// within `cap` of the pixel `centre` and inside [0, n). Works in double until
// the end so that a contact far off the map cannot overflow a cast.
IndexRange clip_range(double lo, double hi, double centre, double cap, std::size_t n, bool& capped) noexcept {
  double ilo = std::ceil(lo);
  double ihi = std::floor(hi);
  const double c = std::floor(centre);
  if (ilo < c - cap || ihi > c + cap) capped = true;
  ilo = std::max({ilo, c - cap, 0.0});
  ihi = std::min({ihi, c + cap, static_cast<double>(n) - 1.0});
  if (!(ilo <= ihi)) return {};
  return {static_cast<std::size_t>(ilo), static_cast<std::size_t>(ihi - ilo) + 1};
}

}  // namespace

SurfaceDeformer::SurfaceDeformer(surface::HeightMap scan, const DeformerParams& params)
    : scan_(std::move(scan)), params_(params) {
  scan_.validate("scan");
  if (scan_.xy_unit != "m")
    throw InvalidParameter("scan.xy_unit", scan_.xy_unit, "must be \"m\" (frame S is in metres)");
  if (scan_.z_unit != "m") throw InvalidParameter("scan.z_unit", scan_.z_unit, "must be \"m\" (a topography channel)");
  for (double z : scan_.data) {
    if (!std::isfinite(z)) throw InvalidParameter("scan.data", z, "must be finite (replace_non_finite first)");
  }
  if (params_.spread_per_contact_radius == 0.0) params_.spread_per_contact_radius = kSpreadPerContactRadius;
  require_positive("spread_per_contact_radius", params_.spread_per_contact_radius);
  require_positive("min_spread_pixels", params_.min_spread_pixels);
  require_closed_interval("cutoff_spreads", params_.cutoff_spreads, 1.0, 10.0);
  require_closed_interval("max_patch_half_width", static_cast<double>(params_.max_patch_half_width), 1.0, 1024.0);

  rule_params_.spread_per_contact_radius = params_.spread_per_contact_radius;
  rule_params_.min_spread = params_.min_spread_pixels * std::min(scan_.dx(), scan_.dy());
  deformed_ = scan_;
  const std::size_t span = 2 * params_.max_patch_half_width + 1;
  ax_.assign(span, 0.0);
  ay_.assign(span, 0.0);
  xs_.assign(span, 0.0);
}

PixelRect SurfaceDeformer::restore_last() noexcept {
  const PixelRect r = last_;
  for (std::size_t row = r.row0; row < r.row0 + r.rows; ++row) {
    const surface::Sample* src = scan_.data.data() + row * scan_.xres + r.col0;
    std::copy(src, src + r.cols, deformed_.data.data() + row * deformed_.xres + r.col0);
  }
  last_ = PixelRect{};
  in_contact_ = false;
  return r;
}

PixelRect SurfaceDeformer::patch_of(const RuleSet& set, bool& capped) const noexcept {
  const double cut = params_.cutoff_spreads;
  const double cap = static_cast<double>(params_.max_patch_half_width);
  const double dx = scan_.dx(), dy = scan_.dy();
  const double q_right = set.rules[0].qx, q_left = set.rules[1].qx;
  const double q_up = set.rules[0].qy, q_down = set.rules[3].qy;
  // Column c has its centre at (c + 0.5) dx; row r at (yres - r - 0.5) dy.
  const IndexRange cols = clip_range((set.x0 - cut * q_left) / dx - 0.5, (set.x0 + cut * q_right) / dx - 0.5,
                                     set.x0 / dx, cap, scan_.xres, capped);
  const double top = static_cast<double>(scan_.yres) - 0.5;
  const IndexRange rows = clip_range(top - (set.y0 + cut * q_up) / dy, top - (set.y0 - cut * q_down) / dy,
                                     static_cast<double>(scan_.yres) - set.y0 / dy, cap, scan_.yres, capped);
  if (cols.count == 0 || rows.count == 0) return {};
  return {rows.lo, cols.lo, rows.count, cols.count};
}

DeformationUpdate SurfaceDeformer::touch(const TipContact& contact) noexcept {
  DeformationUpdate u;
  if (!std::isfinite(contact.x0) || !std::isfinite(contact.y0) || !std::isfinite(contact.depth) ||
      !std::isfinite(contact.contact_radius)) {
    ++ignored_inputs_;
    u.ignored = true;
    return u;
  }
  const bool elastic = params_.recovery == Recovery::kElastic;
  if (elastic) u.restored = restore_last();
  if (contact.depth <= 0.0) {
    last_ = PixelRect{};
    in_contact_ = false;
    return u;
  }

  rules_ = make_rules(scan_, contact, rule_params_);
  const PixelRect p = patch_of(rules_, u.capped);
  if (u.capped) ++capped_updates_;
  in_contact_ = true;
  last_ = p;
  u.written = p;
  if (p.empty()) return u;

  // The memberships are separable (w = A_x A_y inside a quadrant), so each
  // is evaluated once per column and once per row, not once per pixel.
  const double x0 = rules_.x0, y0 = rules_.y0;
  std::size_t split = p.col0 + p.cols;  // first column of the right quadrants
  for (std::size_t k = 0; k < p.cols; ++k) {
    const double x = scan_.x_of_col(p.col0 + k);
    xs_[k] = x;
    const bool right = x >= x0;
    if (right && split == p.col0 + p.cols) split = p.col0 + k;
    ax_[k] = membership(x, x0, right ? rules_.rules[0].qx : rules_.rules[1].qx);
  }
  for (std::size_t k = 0; k < p.rows; ++k) {
    const double y = scan_.y_of_row(p.row0 + k);
    ay_[k] = membership(y, y0, y >= y0 ? rules_.rules[0].qy : rules_.rules[3].qy);
  }

  for (std::size_t k = 0; k < p.rows; ++k) {
    const std::size_t row = p.row0 + k;
    const double y = scan_.y_of_row(row);
    const bool up = y >= y0;
    const surface::Sample* src = scan_.data.data() + row * scan_.xres;
    surface::Sample* dst = deformed_.data.data() + row * deformed_.xres;
    const double wy = ay_[k];
    // Two runs per row, left and right of x0, each with one rule: no branch
    // in the inner loop, which the compiler can then vectorise.
    const QuadrantRule* seg_rule[2] = {&rules_.rules[up ? 1 : 2], &rules_.rules[up ? 0 : 3]};
    const std::size_t seg_begin[2] = {p.col0, split};
    const std::size_t seg_end[2] = {split, p.col0 + p.cols};
    for (int s = 0; s < 2; ++s) {
      const QuadrantRule& r = *seg_rule[s];
      const double row_part = r.b * y + r.c;  // consequent = a x + (b y + c)
      const double* w = ax_.data();
      const double* xs = xs_.data();
      const surface::Sample* in = src + p.col0;
      surface::Sample* res = dst + p.col0;
      const std::size_t j_end = seg_end[s] - p.col0;
      if (elastic) {
        for (std::size_t j = seg_begin[s] - p.col0; j < j_end; ++j)
          res[j] = static_cast<surface::Sample>(in[j] + w[j] * wy * (r.a * xs[j] + row_part));
      } else {
        for (std::size_t j = seg_begin[s] - p.col0; j < j_end; ++j)
          res[j] = std::min(res[j], static_cast<surface::Sample>(in[j] + w[j] * wy * (r.a * xs[j] + row_part)));
      }
    }
  }
  return u;
}

DeformationUpdate SurfaceDeformer::release() noexcept {
  DeformationUpdate u;
  if (params_.recovery == Recovery::kElastic) {
    u.restored = restore_last();
  } else {
    last_ = PixelRect{};
    in_contact_ = false;
  }
  return u;
}

void SurfaceDeformer::reset() noexcept {
  std::copy(scan_.data.begin(), scan_.data.end(), deformed_.data.begin());
  last_ = PixelRect{};
  in_contact_ = false;
}

}  // namespace telenano::deformation
