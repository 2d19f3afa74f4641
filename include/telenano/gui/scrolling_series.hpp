// A fixed-size ring of recent values for the GUI's live plots (Fx, Fy, Fz,
// deflection, positions): push one value per frame, read them oldest first
// through ImGui::PlotLines' offset. No allocation after construction.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace telenano::gui {

class ScrollingSeries {
 public:
  explicit ScrollingSeries(std::size_t capacity = 600) : values_(std::max<std::size_t>(capacity, 1), 0.0f) {}

  void push(float v) noexcept {
    values_[next_] = v;
    next_ = (next_ + 1) % values_.size();
    size_ = std::min(size_ + 1, values_.size());
  }
  void clear() noexcept { next_ = size_ = 0; }

  // The ring itself and the index of the oldest value in it (PlotLines' values_offset).
  const float* data() const noexcept { return values_.data(); }
  std::size_t capacity() const noexcept { return values_.size(); }
  std::size_t size() const noexcept { return size_; }
  std::size_t oldest() const noexcept { return size_ < values_.size() ? 0 : next_; }
  // The newest value (0 when empty).
  float last() const noexcept { return size_ == 0 ? 0.0f : values_[(next_ + values_.size() - 1) % values_.size()]; }
  // Smallest and largest value held (0, 0 when empty).
  std::pair<float, float> range() const noexcept {
    if (size_ == 0) return {0.0f, 0.0f};
    const auto first = values_.begin(), last = values_.begin() + static_cast<std::ptrdiff_t>(size_);
    const auto [lo, hi] = std::minmax_element(first, last);
    return {*lo, *hi};
  }

 private:
  std::vector<float> values_;
  std::size_t next_ = 0;
  std::size_t size_ = 0;
};

}  // namespace telenano::gui
