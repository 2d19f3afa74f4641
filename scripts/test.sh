#!/usr/bin/env bash
# The test job: install what is needed, then
#   1. the fresh-install check: on a fresh Debian 12 minbase (debootstrap, in
#      a chroot) the packages install-deps.sh names are enough to build and
#      run telenano (scripts/fresh-install-check.sh);
#   2. release build with warnings as errors, all tests (ctest);
#   3. ASan + UBSan build, all tests again;
#   4. the libFuzzer targets, each for a bounded time (FUZZ_SECONDS, default 20).
# Usage (as root on Debian 12):  bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --tests
jobs=$(nproc)
fuzz_seconds=${FUZZ_SECONDS:-20}

if [[ -n "${TELENANO_IN_FRESH_ROOT:-}" ]]; then
  echo "== fresh-install check: skipped, this is the fresh root it made =="
else
  echo "== fresh-install check =="
  bash scripts/fresh-install-check.sh
fi

echo "== release build (-Werror) =="
cmake -S . -B build-ci -G Ninja -DCMAKE_BUILD_TYPE=Release -DTELENANO_WERROR=ON >/dev/null
cmake --build build-ci -j "$jobs"
(cd build-ci && ctest --output-on-failure -j "$jobs")

echo "== ASan + UBSan build =="
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTELENANO_SANITIZE=ON \
  -DTELENANO_WERROR=ON -DTELENANO_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j "$jobs"
lsan_supp="$PWD/tests/lsan.supp"   # leaks inside system libraries (fontconfig)
# intercept_tls_get_addr=0: GCC 12's runtime takes a dynamic TLS block that
# happens to start 16 bytes into a page for a pre-2.25 glibc header and reads
# garbage before it, and the leak checker's tracer then dies at exit ("Tracer
# caught signal 11") now and then in the tests that load Mesa, whose drivers
# use dynamic TLS. Fixed in GCC 14 / LLVM 17.
(cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 \
  LSAN_OPTIONS="suppressions=$lsan_supp:print_suppressions=0" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j "$jobs")

if [[ -f fuzz/CMakeLists.txt ]]; then
  echo "== fuzzing, ${fuzz_seconds} s per reader =="
  bash scripts/fuzz.sh "$fuzz_seconds"
fi
