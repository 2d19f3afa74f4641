#include "telenano/runtime/deferred_marks.hpp"

#include <algorithm>
#include <cmath>

#include "telenano/core/error.hpp"

namespace telenano::runtime {

DeferredMarks::DeferredMarks(deformation::SurfaceDeformer& deformer, std::size_t capacity) : deformer_(deformer) {
  if (deformer.params().recovery != deformation::Recovery::kPlastic)
    throw InvalidParameter("deformer", "elastic", "must be plastic: an elastic surface springs back, there is no mark");
  if (capacity == 0) throw InvalidParameter("capacity", 0.0, "must be >= 1");
  queue_.resize(capacity);
}

void DeferredMarks::contact(const deformation::TipContact& c) noexcept {
  if (count_ > 0) {
    deformation::TipContact& last = queue_[(head_ + count_ - 1) % queue_.size()];
    const double reach = 0.25 * std::max(last.contact_radius, c.contact_radius);
    if (std::hypot(c.x0 - last.x0, c.y0 - last.y0) <= reach) {
      if (c.depth > last.depth) last = c;
      return;
    }
  }
  if (count_ == queue_.size()) {
    write_oldest();
    ++written_early_;
  }
  queue_[(head_ + count_) % queue_.size()] = c;
  ++count_;
}

void DeferredMarks::idle() noexcept {
  for (std::size_t i = 0; i < kWritesPerTick && count_ > 0; ++i) write_oldest();
}

void DeferredMarks::write_oldest() noexcept {
  (void)deformer_.touch(queue_[head_]);
  (void)deformer_.release();  // plastic: keeps the mark; ends the deformer's contact
  head_ = (head_ + 1) % queue_.size();
  --count_;
  ++written_;
}

}  // namespace telenano::runtime
