#include "telenano/imaging/picture.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <fmt/format.h>

#include "long_grains.hpp"
#include "telenano/core/error.hpp"
#include "telenano/objects/detect.hpp"
#include "telenano/surface/sampling.hpp"

namespace telenano::imaging {

namespace {

// Distance in the plane from p to the segment a..b [m].
double distance_to_axis(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Eigen::Vector2d p2(p.x(), p.y()), a2(a.x(), a.y()), ab(b.x() - a.x(), b.y() - a.y());
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p2 - a2).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p2 - (a2 + s * ab)).norm();
}

bool inside(const ScanWindow& w, double x, double y) {
  return x >= w.x0 && x <= w.x0 + w.width && y >= w.y0 && y <= w.y0 + w.height;
}

// Cell or pixel v (from 0) of n, clamped to them (0 for NaN).
std::size_t clamp_index(double v, std::size_t n) noexcept {
  if (!(v > 0.0)) return 0;
  return std::min(static_cast<std::size_t>(v), n - 1);
}

// A known object (its number in a list) and a found one, `distance` apart [m].
struct Pair {
  double distance;
  std::size_t known, found;
};

// Every pair of `known` x `found` that `distance(k, i)` puts within reach
// (finite), closest first.
template <class Distance>
std::vector<Pair> closest_pairs(std::size_t known, std::size_t found, Distance distance) {
  std::vector<Pair> pairs;
  for (std::size_t k = 0; k < known; ++k)
    for (std::size_t i = 0; i < found; ++i)
      if (const double d = distance(k, i); std::isfinite(d)) pairs.push_back({d, k, i});
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  return pairs;
}

}  // namespace

Picture::Picture(const surface::HeightMap& substrate, const objects::Scene& scene, double t0,
                 const PictureParameters& p)
    : p_(p), substrate_(substrate), scene_(scene) {
  substrate_.validate("picture");
  if (p.age_cells == 0) throw InvalidParameter("picture.age_cells", 0.0, "must be at least 1");
  // Square cells: age_cells along the longer side.
  const double cell = std::max(substrate_.xreal, substrate_.yreal) / static_cast<double>(p.age_cells);
  cells_x_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(substrate_.xreal / cell - 1e-9)));
  cells_y_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(substrate_.yreal / cell - 1e-9)));
  imaged_.assign(cells_x_ * cells_y_, t0);
  changed_.assign(cells_x_ * cells_y_, 0);
}

std::pair<std::size_t, std::size_t> Picture::cell_of(double x, double y) const noexcept {
  const std::size_t col = clamp_index(x / substrate_.xreal * static_cast<double>(cells_x_), cells_x_);
  const std::size_t row = clamp_index((1.0 - y / substrate_.yreal) * static_cast<double>(cells_y_), cells_y_);
  return {row, col};
}

void Picture::mark_changed(double x0, double y0, double x1, double y1) {
  const auto [r0, c0] = cell_of(std::min(x0, x1), std::max(y0, y1));
  const auto [r1, c1] = cell_of(std::max(x0, x1), std::min(y0, y1));
  for (std::size_t r = r0; r <= r1; ++r) {
    for (std::size_t c = c0; c <= c1; ++c) changed_[r * cells_x_ + c] = 1;
  }
}

void Picture::refind_rods(const surface::HeightMap& image, const objects::Detection& d, const ScanWindow& w,
                          double pixel, const std::function<bool(double, double)>& followed, RescanUpdate& u) {
  // The long grains, moved into S.
  std::vector<detail::LongGrain> longs = detail::long_grains(image, d.mask_level, d.median, d.min_height, 2.0 * pixel);
  for (detail::LongGrain& g : longs) g.mid += Vec3(w.x0, w.y0, 0.0);
  // The known rods as units: a rigid rod, or a chain of joined segments
  // (the world's elastic rods, docs/objects.md), seen in the window.
  std::vector<objects::Rod>& rods = scene_.rods;
  struct Unit {
    std::size_t first = 0, last = 0;  // rods[first..last]
    Vec3 end0, end1;
  };
  std::vector<Unit> units;
  for (std::size_t k = 0; k < rods.size(); ++k) {
    if (rods[k].joined && !units.empty()) {
      units.back().last = k;
      units.back().end1 = rods[k].end1_S;
    } else {
      units.push_back({k, k, rods[k].end0_S, rods[k].end1_S});
    }
  }
  std::vector<std::size_t> known;
  for (std::size_t k = 0; k < units.size(); ++k) {
    const Vec3 mid = 0.5 * (units[k].end0 + units[k].end1);
    if (inside(w, mid.x(), mid.y()) && followed(mid.x() - w.x0, mid.y() - w.y0)) known.push_back(k);
  }
  // How far a rod may have gone: as far as a sphere of its radius, or half its length (turned about an end).
  const auto reach = [&](const Unit& n) {
    return std::max(p_.match_radii * rods[n.first].radius, 0.5 * (n.end1 - n.end0).norm());
  };
  const std::vector<Pair> pairs = closest_pairs(known.size(), longs.size(), [&](std::size_t k, std::size_t i) {
    const Unit& n = units[known[k]];
    const double dist = (longs[i].mid - 0.5 * (n.end0 + n.end1)).head<2>().norm();
    return dist <= reach(n) ? dist : std::numeric_limits<double>::infinity();
  });
  std::vector<bool> known_done(known.size(), false), taken(longs.size(), false);
  std::vector<objects::Rod> pieces;
  const double base = d.median;  // the window's substrate level: the rods rest on it
  for (const Pair& pr : pairs) {
    if (taken[pr.found]) continue;
    taken[pr.found] = true;
    const Unit& n = units[known[pr.known]];
    const double radius = rods[n.first].radius;
    const Vec3 up(0.0, 0.0, base + radius);
    const detail::LongGrain& g = longs[pr.found];
    Vec3 a = g.mid - 0.5 * g.axis * g.dir + up, b = g.mid + 0.5 * g.axis * g.dir + up;
    // A grain nearly as long as the unit is all of it: it keeps its length
    // (a bend widens the grain, which shortens length - breadth).
    const double known_length = (n.end1 - n.end0).norm(), seen_length = (b - a).norm();
    if (!known_done[pr.known] && seen_length >= 0.9 * known_length && seen_length > 0.0) {
      const Vec3 mid = 0.5 * (a + b), half = 0.5 * known_length / seen_length * (b - a);
      a = mid - half;
      b = mid + half;
    }
    // end0 stays the end nearer where end0 was.
    if ((a - n.end0).head<2>().norm() > (b - n.end0).head<2>().norm()) std::swap(a, b);
    if (known_done[pr.known]) {  // another long grain where the rod was: a piece of it
      objects::Rod piece = rods[n.first];
      piece.end0_S = a;
      piece.end1_S = b;
      piece.joined = false;
      pieces.push_back(piece);
      continue;
    }
    known_done[pr.known] = true;
    ++u.rods_found;
    if (std::max((a - n.end0).head<2>().norm(), (b - n.end1).head<2>().norm()) > pixel) ++u.rods_moved;
    // The unit along the grain's axis, its segments in equal parts of it.
    const auto segments = static_cast<double>(n.last - n.first + 1);
    for (std::size_t k = n.first; k <= n.last; ++k) {
      const double s0 = static_cast<double>(k - n.first) / segments,
                   s1 = static_cast<double>(k - n.first + 1) / segments;
      rods[k].end0_S = a + s0 * (b - a);
      rods[k].end1_S = a + s1 * (b - a);
    }
  }
  u.rods_found += pieces.size();
  // Those not found again are gone; the pieces come after the rest.
  std::vector<objects::Rod> next;
  for (std::size_t k = 0, j = 0; k < units.size(); ++k) {
    const bool in_window = j < known.size() && known[j] == k;
    if (in_window && !known_done[j++]) {
      ++u.rods_vanished;
      continue;
    }
    next.insert(next.end(), rods.begin() + static_cast<std::ptrdiff_t>(units[k].first),
                rods.begin() + static_cast<std::ptrdiff_t>(units[k].last + 1));
  }
  next.insert(next.end(), pieces.begin(), pieces.end());
  rods = std::move(next);
}

RescanUpdate Picture::apply_rescan(const surface::HeightMap& height, const ScanWindow& window, double t,
                                   const std::vector<std::uint8_t>* tracked) {
  height.validate("rescan");
  const ScanWindow w = resolve_window(window, substrate_);
  if (std::abs(height.xreal - w.width) > 1e-9 * w.width || std::abs(height.yreal - w.height) > 1e-9 * w.height) {
    throw InvalidParameter("rescan", fmt::format("{:g} x {:g} m", height.xreal, height.yreal),
                           fmt::format("must be the window's {:g} x {:g} m", w.width, w.height));
  }
  if (tracked != nullptr && tracked->size() != height.data.size()) {
    throw InvalidParameter("rescan", fmt::format("{} tracked flags", tracked->size()),
                           fmt::format("must be one per pixel ({})", height.data.size()));
  }
  // Whether a line followed the surface at (x, y) of the window [m]: its nearest pixel's flag.
  const auto followed = [&](double x, double y) {
    if (tracked == nullptr) return true;
    const std::size_t c = clamp_index(x / height.dx(), height.xres);
    const std::size_t r = clamp_index((height.yreal - y) / height.dy(), height.yres);
    return (*tracked)[r * height.xres + c] != 0;
  };
  // Where no line followed, the picture keeps what it had: the image holds
  // its substrate there, so that a parachute's tail is no particle.
  RescanUpdate u;
  surface::HeightMap image = height;
  if (tracked != nullptr) {
    for (std::size_t r = 0; r < image.yres; ++r) {
      for (std::size_t c = 0; c < image.xres; ++c) {
        if ((*tracked)[r * image.xres + c] != 0) continue;
        image.set(r, c, surface::height_bilinear(substrate_, w.x0 + image.x_of_col(c), w.y0 + image.y_of_row(r)));
        ++u.untracked;
      }
    }
  }
  // The particles in the image, as stored (its heights are frame S's).
  objects::DetectOptions opt;
  opt.levelling = objects::DetectLevelling::kNone;
  opt.min_height_floor = p_.min_height;  // the noise's own cut when higher
  const objects::Detection d = objects::detect_particles(image, opt, "rescan");
  const surface::HeightMap filled = objects::fill_substrate(d);
  const objects::DetectedScene found = objects::detected_scene(d, filled, p_.material);

  // The window's substrate from the image without its particles.
  for (std::size_t r = 0; r < substrate_.yres; ++r) {
    const double y = substrate_.y_of_row(r);
    if (y < w.y0 || y > w.y0 + w.height) continue;
    for (std::size_t c = 0; c < substrate_.xres; ++c) {
      const double x = substrate_.x_of_col(c);
      if (x < w.x0 || x > w.x0 + w.width || !followed(x - w.x0, y - w.y0)) continue;
      substrate_.set(r, c, surface::height_bilinear(filled, x - w.x0, y - w.y0));
    }
  }

  // The rods, then the spheres: those found replace those known in the window.
  refind_rods(image, d, w, height.dx(), followed, u);
  const Vec3 shift(w.x0, w.y0, 0.0);
  std::vector<objects::Sphere> fresh;
  for (objects::Sphere s : found.scene.spheres) {
    s.centre_S += shift;
    // A rod's grain (or a part the watershed cut off it) is the rod's.
    const bool on_rod = std::any_of(scene_.rods.begin(), scene_.rods.end(), [&](const objects::Rod& rod) {
      return distance_to_axis(s.centre_S, rod.end0_S, rod.end1_S) < rod.radius + 2.0 * height.dx();
    });
    if (!on_rod) fresh.push_back(s);
  }
  u.detected = fresh.size();
  // Known spheres in the window and those found, paired closest first.
  std::vector<objects::Sphere> kept;
  std::vector<std::size_t> known;
  for (std::size_t k = 0; k < scene_.spheres.size(); ++k) {
    const objects::Sphere& old = scene_.spheres[k];
    // One where no line followed is not seen again, nor gone.
    if (inside(w, old.centre_S.x(), old.centre_S.y()) && followed(old.centre_S.x() - w.x0, old.centre_S.y() - w.y0)) {
      known.push_back(k);
    } else {
      kept.push_back(old);
    }
  }
  const std::vector<Pair> pairs = closest_pairs(known.size(), fresh.size(), [&](std::size_t k, std::size_t i) {
    const objects::Sphere& old = scene_.spheres[known[k]];
    const double dist = (fresh[i].centre_S - old.centre_S).head<2>().norm();
    return dist <= p_.match_radii * old.radius && std::abs(fresh[i].radius - old.radius) <= 0.5 * old.radius
               ? dist
               : std::numeric_limits<double>::infinity();
  });
  std::vector<bool> known_done(known.size(), false), matched(fresh.size(), false);
  for (const Pair& pr : pairs) {
    if (known_done[pr.known] || matched[pr.found]) continue;
    known_done[pr.known] = matched[pr.found] = true;
    fresh[pr.found].material = scene_.spheres[known[pr.known]].material;
    if (pr.distance > height.dx()) ++u.moved;
    u.largest_move = std::max(u.largest_move, pr.distance);
  }
  u.vanished = static_cast<std::size_t>(std::count(known_done.begin(), known_done.end(), false));
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    if (!matched[i]) ++u.appeared;
    kept.push_back(fresh[i]);
  }
  scene_.spheres = std::move(kept);

  for (std::size_t r = 0; r < cells_y_; ++r) {
    for (std::size_t c = 0; c < cells_x_; ++c) {
      const double x = (static_cast<double>(c) + 0.5) * substrate_.xreal / static_cast<double>(cells_x_);
      const double y = (1.0 - (static_cast<double>(r) + 0.5) / static_cast<double>(cells_y_)) * substrate_.yreal;
      if (!inside(w, x, y) || !followed(x - w.x0, y - w.y0)) continue;
      imaged_[r * cells_x_ + c] = t;
      changed_[r * cells_x_ + c] = 0;
    }
  }
  ++version_;
  return u;
}

}  // namespace telenano::imaging
