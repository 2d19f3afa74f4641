#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each reader's
# (and the scene and session files', the --fixture specs', the experiment configurations' and the DDS
# Security documents') fuzzer for a
# bounded time on a seed corpus made by our own writers (and the shipped configs/*.toml).
# Usage: bash scripts/fuzz.sh [SECONDS_PER_READER]   (default 20)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DTELENANO_FUZZ=ON -DTELENANO_BUILD_TESTS=OFF \
  -DTELENANO_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 >/dev/null
readers=(gwy gsf nanoscope sxm ascii png scene recording fixture config permissions)
cmake --build build-fuzz -j "$(nproc)" --target fuzz_make_corpus "${readers[@]/#/fuzz_}"
rm -rf build-fuzz/corpus build-fuzz/work
build-fuzz/fuzz/fuzz_make_corpus build-fuzz/corpus
mkdir -p build-fuzz/corpus/config
cp configs/*.toml build-fuzz/corpus/config/
for r in "${readers[@]}"; do
  mkdir -p "build-fuzz/work/$r"
  echo "fuzzing $r for ${seconds} s"
  build-fuzz/fuzz/fuzz_"$r" -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 "build-fuzz/work/$r" "build-fuzz/corpus/$r" 2>&1 | tail -n 12
  # libFuzzer exits non-zero on a crash; pipefail carries it out.
done
echo "fuzzing: no crash in ${#readers[@]} readers"
