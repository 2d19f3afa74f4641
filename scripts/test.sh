#!/usr/bin/env bash
# The test job: install what is needed, check the C++ style (.clang-format), then
#   1. the fresh-install check: on a fresh Debian 12 minbase (debootstrap, in
#      a chroot) the packages install-deps.sh names are enough to build and
#      run telenano (scripts/fresh-install-check.sh);
#   2. release build with warnings as errors, all tests (ctest; the Python
#      API's pytest suite, python_api, included);
#   3. ASan + UBSan build, all tests again (the C++ suites: the Python module
#      is not built with the sanitizers, docs/python.md);
#   4. the libFuzzer targets, each for a bounded time (FUZZ_SECONDS, default 20).
# Usage (as root on Debian 12):  bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
started=$SECONDS
echo "== install-deps =="
bash scripts/install-deps.sh --tests
jobs=$(nproc)
fuzz_seconds=${FUZZ_SECONDS:-20}
# One translation unit per 16 sources: the headers (Eigen, fmt, GoogleTest)
# are parsed once per batch (a full release build: about 6 min on 2 cores).
unity=(-DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16)
# A test that hangs fails after 10 min instead of holding the job (the
# longest test takes about 1 min under AddressSanitizer on a loaded machine).
ctest_args=(--output-on-failure -j "$jobs" --timeout 600)
stage_start=$started
stage() {  # prints how long the previous stage took, then the next one's title
  echo "   (took $((SECONDS - stage_start)) s, $((SECONDS - started)) s in all)"
  stage_start=$SECONDS
  echo "== $1 =="
}

stage "style: clang-format-14 --dry-run -Werror on src/, include/ and python/src/"
find src include python/src -name '*.cpp' -o -name '*.hpp' -o -name '*.h' | sort | xargs clang-format-14 --dry-run -Werror

if [[ -n "${TELENANO_IN_FRESH_ROOT:-}" ]]; then
  stage "fresh-install check: skipped, this is the fresh root it made"
else
  stage "fresh-install check"
  bash scripts/fresh-install-check.sh
fi

stage "release build (-Werror)"
cmake -S . -B build-ci -G Ninja -DCMAKE_BUILD_TYPE=Release -DTELENANO_WERROR=ON "${unity[@]}" >/dev/null
cmake --build build-ci -j "$jobs"
stage "release tests"
(cd build-ci && ctest "${ctest_args[@]}")

stage "ASan + UBSan build"
# -g1: line numbers in the reports, without the full debug information that
# slows the build. -O2: the stations' ticks stay within their 1 ms period.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1" -DTELENANO_SANITIZE=ON -DTELENANO_WERROR=ON -DTELENANO_BUILD_BENCH=OFF \
  "${unity[@]}" >/dev/null
cmake --build build-asan -j "$jobs"
stage "ASan + UBSan tests"
lsan_supp="$PWD/tests/lsan.supp"   # leaks inside system libraries (fontconfig)
# intercept_tls_get_addr=0: GCC 12's runtime takes a dynamic TLS block that
# happens to start 16 bytes into a page for a pre-2.25 glibc header and reads
# garbage before it, and the leak checker's tracer then dies at exit ("Tracer
# caught signal 11") now and then in the tests that load Mesa, whose drivers
# use dynamic TLS. Fixed in GCC 14 / LLVM 17.
(cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 \
  LSAN_OPTIONS="suppressions=$lsan_supp:print_suppressions=0" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest "${ctest_args[@]}")

if [[ -f fuzz/CMakeLists.txt ]]; then
  stage "fuzzing, ${fuzz_seconds} s per reader"
  bash scripts/fuzz.sh "$fuzz_seconds"
fi
stage "done"
