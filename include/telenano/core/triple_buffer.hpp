// Triple buffer: one writer publishes snapshots, one reader takes the newest.
//
// The haptic thread publishes its State here every tick; the viewer reads the
// latest one at its own rate. Neither side ever waits for the other, and the
// reader never sees a half-written snapshot. write_buffer()/publish() and
// read() are real-time safe: noexcept, no allocation, one atomic exchange.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace telenano {

template <class T>
class TripleBuffer {
 public:
  TripleBuffer() = default;
  explicit TripleBuffer(const T& initial) { buffers_.fill(initial); }
  TripleBuffer(const TripleBuffer&) = delete;
  TripleBuffer& operator=(const TripleBuffer&) = delete;

  // Writer side: the buffer to fill; stays the writer's until publish().
  T& write_buffer() noexcept { return buffers_[write_]; }

  // Writer side: makes the filled buffer the newest snapshot.
  void publish() noexcept {
    const std::uint8_t old = middle_.exchange(static_cast<std::uint8_t>(write_ | kFresh), std::memory_order_acq_rel);
    write_ = old & kIndex;
  }

  // Reader side: the newest published snapshot (the same one as last time
  // when nothing new was published). The reference stays valid and unchanged
  // until the next call to read() or has_new().
  const T& read() noexcept {
    if (middle_.load(std::memory_order_relaxed) & kFresh) {
      const std::uint8_t old = middle_.exchange(read_, std::memory_order_acq_rel);
      read_ = old & kIndex;
    }
    return buffers_[read_];
  }

  // Reader side: whether a snapshot newer than the last read() is waiting.
  bool has_new() const noexcept { return (middle_.load(std::memory_order_acquire) & kFresh) != 0; }

 private:
  static constexpr std::uint8_t kIndex = 0x3;  // low bits: which buffer
  static constexpr std::uint8_t kFresh = 0x4;  // set by publish, cleared by read
  std::array<T, 3> buffers_{};
  std::uint8_t write_ = 0;               // owned by the writer
  std::uint8_t read_ = 1;                // owned by the reader
  std::atomic<std::uint8_t> middle_{2};  // shared: index of the spare buffer + fresh bit
};

}  // namespace telenano
