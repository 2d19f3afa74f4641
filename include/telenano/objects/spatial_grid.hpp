// A uniform grid of square cells over the scan area, each holding the ids
// of the objects whose reference point (a sphere's centre, a rod's
// mid-point) lies in it, as intrusive doubly linked lists in preallocated
// arrays: inserting, moving across cells and removing are O(1) and allocate
// nothing, so the slave's substep can keep it current. A query for the
// points within r of (x, y) visits only the cells that disc touches (3 x 3
// when r <= the cell size). docs/objects.md, "The grid".
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "telenano/objects/scene.hpp"

namespace telenano::objects {

class SpatialGrid {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  // Most cells built; a finer request grows the cells to stay within it.
  static constexpr std::size_t kMaxCells = std::size_t{1} << 22;

  SpatialGrid() = default;
  // Setup (allocates): cells of at least `cell_size` [m] over `area`, room
  // for ids 0 .. capacity - 1. Throws InvalidParameter ("cell_size",
  // "area") for a size not finite and > 0 or an empty area.
  SpatialGrid(const SceneArea& area, double cell_size, std::size_t capacity);

  double cell_size() const noexcept { return cell_; }
  std::size_t columns() const noexcept { return nx_; }
  std::size_t rows() const noexcept { return ny_; }
  std::size_t capacity() const noexcept { return x_.size(); }

  // Real-time: put id at (x, y) [m] (clamped into the area), moving it from
  // its old cell when it was in; ids >= capacity() are ignored.
  void place(std::uint32_t id, double x, double y) noexcept;
  // Real-time: take id out.
  void remove(std::uint32_t id) noexcept;
  bool contains(std::uint32_t id) const noexcept { return id < cell_of_.size() && cell_of_[id] != kNone; }

  // Real-time: calls f(id) for every id whose point lies within r [m] of
  // (x, y), each once, in no particular order; returns the cells visited.
  template <class F>
  std::size_t for_each_near(double x, double y, double r, F&& f) const noexcept {
    if (nx_ == 0 || !(r >= 0.0)) return 0;
    const std::size_t c0 = column_of(x - r), c1 = column_of(x + r);
    const std::size_t r0 = row_of(y - r), r1 = row_of(y + r);
    const double r2 = r * r;
    std::size_t visited = 0;
    for (std::size_t row = r0; row <= r1; ++row) {
      for (std::size_t col = c0; col <= c1; ++col) {
        ++visited;
        for (std::uint32_t id = head_[row * nx_ + col]; id != kNone; id = next_[id]) {
          const double dx = x_[id] - x, dy = y_[id] - y;
          if (dx * dx + dy * dy <= r2) f(id);
        }
      }
    }
    return visited;
  }

 private:
  std::size_t column_of(double x) const noexcept { return index_of(x - area_.x_min, nx_); }
  std::size_t row_of(double y) const noexcept { return index_of(y - area_.y_min, ny_); }
  std::size_t index_of(double d, std::size_t n) const noexcept {
    const double i = std::floor(d / cell_);
    if (!(i > 0.0)) return 0;  // NaN too
    if (i >= static_cast<double>(n - 1)) return n - 1;
    return static_cast<std::size_t>(i);
  }
  void unlink(std::uint32_t id) noexcept;

  SceneArea area_{0.0, 0.0, 0.0, 0.0};
  double cell_ = 0.0;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> head_;     // first id of each cell
  std::vector<std::uint32_t> next_;     // next id in its cell
  std::vector<std::uint32_t> prev_;     // previous id in its cell (kNone: the head)
  std::vector<std::uint32_t> cell_of_;  // cell of each id (kNone: not in)
  std::vector<double> x_, y_;           // each id's point [m]
};

}  // namespace telenano::objects
