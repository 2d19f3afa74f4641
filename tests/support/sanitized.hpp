// Whether this test binary runs under AddressSanitizer.
#pragma once

namespace telenano::test {

// Its ticks take several times their release time. A 1 kHz station on a
// loaded 2-core machine then misses most of its periods, and since its
// instrument advances a fixed step per tick, it falls behind the master's
// wall-clock script and does not reach the depth the script commands. The
// tests of what a touch measures over the network check that in the release
// build; under the sanitizer they run the same pipeline for its memory errors.
inline constexpr bool kSanitized =
#if defined(__SANITIZE_ADDRESS__)
    true;
#else
    false;
#endif

inline constexpr const char* kSanitizedSkip =
    "the touch's forces are checked in the release build: under AddressSanitizer a loaded "
    "machine's station falls behind the master's script";

}  // namespace telenano::test
