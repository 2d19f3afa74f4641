#include "telenano/objects/spatial_grid.hpp"

#include <algorithm>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::objects {

SpatialGrid::SpatialGrid(const SceneArea& area, double cell_size, std::size_t capacity) : area_(area) {
  require_positive("cell_size", cell_size);
  const double w = area.x_max - area.x_min, h = area.y_max - area.y_min;
  if (!(w > 0.0 && h > 0.0 && std::isfinite(w) && std::isfinite(h))) {
    throw InvalidParameter("area", w > 0.0 ? h : w, "must have a finite width and height > 0 [m]");
  }
  cell_ = cell_size;
  // Cells grow until there are at most kMaxCells of them.
  for (;;) {
    const double nx = std::max(1.0, std::ceil(w / cell_)), ny = std::max(1.0, std::ceil(h / cell_));
    if (nx * ny <= static_cast<double>(kMaxCells)) {
      nx_ = static_cast<std::size_t>(nx);
      ny_ = static_cast<std::size_t>(ny);
      break;
    }
    cell_ *= 1.5;
  }
  head_.assign(nx_ * ny_, kNone);
  next_.assign(capacity, kNone);
  prev_.assign(capacity, kNone);
  cell_of_.assign(capacity, kNone);
  x_.assign(capacity, 0.0);
  y_.assign(capacity, 0.0);
}

void SpatialGrid::unlink(std::uint32_t id) noexcept {
  const std::uint32_t cell = cell_of_[id];
  if (prev_[id] != kNone) {
    next_[prev_[id]] = next_[id];
  } else {
    head_[cell] = next_[id];
  }
  if (next_[id] != kNone) prev_[next_[id]] = prev_[id];
  next_[id] = prev_[id] = kNone;
  cell_of_[id] = kNone;
}

void SpatialGrid::place(std::uint32_t id, double x, double y) noexcept {
  if (id >= cell_of_.size() || nx_ == 0) return;
  x = std::clamp(x, area_.x_min, area_.x_max);
  y = std::clamp(y, area_.y_min, area_.y_max);
  x_[id] = x;
  y_[id] = y;
  const auto cell = static_cast<std::uint32_t>(row_of(y) * nx_ + column_of(x));
  if (cell_of_[id] == cell) return;
  if (cell_of_[id] != kNone) unlink(id);
  next_[id] = head_[cell];
  prev_[id] = kNone;
  if (head_[cell] != kNone) prev_[head_[cell]] = id;
  head_[cell] = id;
  cell_of_[id] = cell;
}

void SpatialGrid::remove(std::uint32_t id) noexcept {
  if (contains(id)) unlink(id);
}

}  // namespace telenano::objects
