// Single-producer single-consumer ring buffer, wait-free on both sides.
//
// Carries loop samples from the haptic thread to the recorder and commands
// from the GUI/CLI into the haptic thread. The capacity is fixed at
// construction (the only allocation); push and pop are real-time safe:
// noexcept, no allocation, no lock, two atomic operations each. Exactly one
// thread may push and exactly one (other) thread may pop.
#pragma once

#include <atomic>
#include <bit>
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>

#include "telenano/core/error.hpp"

namespace telenano {

template <class T>
class SpscRing {
  static_assert(std::is_trivially_copyable_v<T>, "SpscRing carries plain data so that push/pop never run user code");

 public:
  // Holds at least `min_capacity` elements (rounded up to a power of two).
  // Not real-time safe: allocates. Throws InvalidParameter for 0 or a size
  // too large to allocate.
  explicit SpscRing(std::size_t min_capacity) {
    if (min_capacity == 0 || min_capacity > (std::size_t{1} << 40))
      throw InvalidParameter("ring capacity", static_cast<double>(min_capacity), "must be in [1, 2^40] elements");
    capacity_ = std::bit_ceil(min_capacity);
    mask_ = capacity_ - 1;
    slots_ = std::make_unique<T[]>(capacity_);
  }
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  // Producer side. Returns false (and drops nothing already queued) when full.
  bool push(const T& value) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_cache_ == capacity_) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head - tail_cache_ == capacity_) return false;
    }
    slots_[head & mask_] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer side. Returns false when empty.
  bool pop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_cache_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail == head_cache_) return false;
    }
    out = slots_[tail & mask_];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Elements queued now; exact only when called from one of the two sides
  // while the other is idle, an estimate otherwise.
  std::size_t size() const noexcept {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  std::size_t capacity() const noexcept { return capacity_; }

 private:
  // Producer and consumer indices on separate cache lines so that the two
  // threads do not invalidate each other's line on every operation.
  static constexpr std::size_t kLine = 64;
  alignas(kLine) std::atomic<std::size_t> head_{0};  // next slot to write (producer)
  std::size_t tail_cache_ = 0;                       // producer's last view of tail_
  alignas(kLine) std::atomic<std::size_t> tail_{0};  // next slot to read (consumer)
  std::size_t head_cache_ = 0;                       // consumer's last view of head_
  alignas(kLine) std::size_t capacity_ = 0;
  std::size_t mask_ = 0;
  std::unique_ptr<T[]> slots_;
};

}  // namespace telenano
