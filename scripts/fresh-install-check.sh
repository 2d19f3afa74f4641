#!/usr/bin/env bash
# The README's set-up on a fresh Debian 12 (bookworm) minbase.
#
# Builds a minimal root with debootstrap once and keeps it, pristine, outside
# the repository. Each check runs in a throw-away copy of it (an overlay): it
# installs telenano's packages with `scripts/install-deps.sh --tests`,
# configures the project (tests and benchmarks on, so that every package they
# need is looked for), builds the `telenano` and `telenano_python` targets,
# imports telenano (the Python API), runs `telenano --help`
# and one headless `telenano render`; then it checks that the tools the test
# suite calls are there. A package the build needs but install-deps.sh does
# not name fails here, even when the machine running the check has it.
#
# Usage (as root):  bash scripts/fresh-install-check.sh [--full] [--worktree] [--keep]
#   --full      then run the README's two commands in the root as well:
#               scripts/demo.sh (headless) and scripts/test.sh (about 40 min)
#   --worktree  check the working tree as it is (uncommitted changes too),
#               not the last commit (`git archive HEAD`)
#   --keep      keep the copy's changes (its path is printed) for a look inside
# Environment:
#   TELENANO_FRESH_CACHE  the pristine root, the downloaded packages and the
#                         last run's logs (default /var/cache/telenano-fresh)
#   TELENANO_FRESH_LOG_LINES  lines of a failed step's log to print (default 40)
# A failure names the step and prints the end of its log; the exit code is 1.
# Every mount lives in a private mount namespace: it is gone when the check
# ends, however it ends, and the explicit unmounts on exit are for tidiness.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
cache=${TELENANO_FRESH_CACHE:-/var/cache/telenano-fresh}
log_lines=${TELENANO_FRESH_LOG_LINES:-40}
full=0 worktree=0 keep=0
for a in "$@"; do
  case "$a" in
    --full) full=1 ;;
    --worktree) worktree=1 ;;
    --keep) keep=1 ;;
    -h|--help) sed -n '2,26p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fresh-install check: unknown option '$a' (see --help)" >&2; exit 2 ;;
  esac
done

say() { echo "fresh-install check: $*"; }
die() { echo "fresh-install check: $*" >&2; exit 1; }

[[ $(id -u) == 0 ]] || die "must run as root (debootstrap, mount and chroot need it)"

# Re-run inside a private mount namespace, so that no mount outlives the check.
if [[ -z "${TELENANO_FRESH_NS:-}" ]]; then
  command -v unshare >/dev/null || die "unshare (util-linux) is missing"
  export TELENANO_FRESH_NS=1
  exec unshare --mount --propagation private bash "$0" "$@"
fi

shared=$(cd "$repo/../shared" 2>/dev/null && pwd) ||
  die "../shared is missing beside the checkout ($repo/../shared): the tests need its scans"
command -v debootstrap >/dev/null ||
  die "debootstrap is missing: apt-get install debootstrap (scripts/install-deps.sh --tests installs it)"

# The mirror the machine's own bookworm sources name (deb822 first, then the
# one-line format); deb.debian.org if neither names one.
mirror=""
if [[ -f /etc/apt/sources.list.d/debian.sources ]]; then
  mirror=$(awk 'BEGIN { RS = "" }
    /Suites:[^\n]*[ \t]bookworm([ \t\n]|$)/ && !/security/ {
      if (match($0, /URIs:[ \t]*[^ \t\n]+/)) { s = substr($0, RSTART, RLENGTH); sub(/URIs:[ \t]*/, "", s); print s; exit } }' \
    /etc/apt/sources.list.d/debian.sources)
fi
if [[ -z "$mirror" && -f /etc/apt/sources.list ]]; then
  mirror=$(awk '$1 == "deb" && $3 == "bookworm" { print $2; exit }' /etc/apt/sources.list)
fi
mirror=${mirror:-http://deb.debian.org/debian}

mkdir -p "$cache"
base=$cache/bookworm-minbase        # the pristine root, never written after debootstrap
archives=$cache/apt-archives         # downloaded .debs, reused by later runs
run=$cache/run                       # this run: overlay layers and logs
logs=$run/logs

step_log=""
fail_step() {  # step name, exit code
  echo "fresh-install check: step '$1' failed (exit $2); the last $log_lines lines of $step_log:" >&2
  tail -n "$log_lines" "$step_log" >&2 || true
  exit 1
}
# Runs "$@" as step $1 with its output in logs/$1.log.
step() {
  local name=$1
  shift
  step_log=$logs/$name.log
  say "$name"
  local t0=$SECONDS rc=0
  "$@" >"$step_log" 2>&1 || rc=$?
  ((rc == 0)) || fail_step "$name" "$rc"
  say "$name: done in $((SECONDS - t0)) s"
}

# A run killed before its cleanup leaves its mounts (the overlay, /dev, /sys,
# the archives) under $run: unmount them first, or removing $run would delete
# through them.
leftover_mounts() { awk -v r="$run/" 'index($2 "/", r) == 1 { print $2 }' /proc/self/mounts | sort -r; }
for m in $(leftover_mounts); do
  say "unmounting $m, left by an earlier run"
  umount -R "$m" 2>/dev/null || umount -l "$m"
done
[[ -z $(leftover_mounts) ]] || die "mounts are still under $run: $(leftover_mounts | tr '\n' ' ')"
rm -rf --one-file-system "$run"
mkdir -p "$logs" "$archives/partial"

if [[ ! -f "$base/.telenano-fresh-root" ]]; then
  rm -rf "$base" "$base.partial"
  step debootstrap debootstrap --variant=minbase bookworm "$base.partial" "$mirror"
  touch "$base.partial/.telenano-fresh-root"
  mv "$base.partial" "$base"
else
  say "debootstrap: reusing the root in $base"
fi

root=$run/root
cleanup() {
  local rc=$?
  set +e
  for m in proc sys dev var/cache/apt/archives; do
    mountpoint -q "$root/$m" 2>/dev/null && umount -R "$root/$m"
  done
  mountpoint -q "$root" 2>/dev/null && umount "$root"
  if ((keep)); then
    say "the copy's changes are kept in $run/upper (over $base); logs in $logs"
  else
    rm -rf "$run/upper" "$run/work" "$run/copy"
  fi
  exit $rc
}
trap cleanup EXIT

# A throw-away copy of the root: an overlay on the pristine one, or a plain
# copy where overlays cannot be mounted.
mkdir -p "$root" "$run/upper" "$run/work"
if ! mount -t overlay overlay -o "lowerdir=$base,upperdir=$run/upper,workdir=$run/work" "$root" 2>"$logs/overlay.log"; then
  say "no overlay ($(cat "$logs/overlay.log")); copying the root instead"
  rm -rf "$run/upper"
  cp -a "$base" "$run/copy"
  mount --bind "$run/copy" "$root"
fi
mount -t proc proc "$root/proc"
mount --rbind /sys "$root/sys"
mount --make-rslave "$root/sys"
mount --rbind /dev "$root/dev"
mount --make-rslave "$root/dev"
mount --bind "$archives" "$root/var/cache/apt/archives"

# The network and the mirror as the machine reaches them: its resolver, its
# bookworm sources (updates and security too, as a new machine has them) and
# the Acquire settings its mirror needs (a snapshot mirror's Release files
# are past their Valid-Until).
cp /etc/resolv.conf "$root/etc/resolv.conf"
if [[ -f /etc/apt/sources.list.d/debian.sources ]]; then
  cp /etc/apt/sources.list.d/debian.sources "$root/etc/apt/sources.list.d/debian.sources"
  rm -f "$root/etc/apt/sources.list"
fi
apt-config dump | grep -E '^Acquire::(Check-Valid-Until|Check-Date|https?::Proxy) ' \
  >"$root/etc/apt/apt.conf.d/99telenano-fresh-check" || true
echo 'APT::Keep-Downloaded-Packages "true";' >>"$root/etc/apt/apt.conf.d/99telenano-fresh-check"

# The checkout and ../shared, as a new user has them.
mkdir -p "$root/work/main" "$root/work/shared"
if ((worktree)); then
  tar -C "$repo" --exclude='./build*' --exclude=./.git -cf - . | tar -C "$root/work/main" -xf -
else
  git -C "$repo" archive HEAD | tar -C "$root/work/main" -xf -
fi
cp -a "$shared/." "$root/work/shared/"

# Runs a shell command in the root, in /work/main, with a clean environment;
# with offline=1 in a network namespace of its own that has only a loopback.
offline=0
in_root() {
  local net=() lo=""
  if ((offline)); then net=(unshare --net) lo="ip link set lo up && "; fi
  "${net[@]}" chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb DEBIAN_FRONTEND=noninteractive \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin TELENANO_IN_FRESH_ROOT=1 \
    ${CI:+CI="$CI"} bash -euo pipefail -c "cd /work/main && $lo$1"
}

step install-deps in_root 'bash scripts/install-deps.sh --tests'
# Unoptimised: what is checked is what the build finds, and -O0 builds in
# about half the time of the demo's release build.
step configure in_root 'cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0 -DCMAKE_C_FLAGS_DEBUG=-O0 -DTELENANO_WERROR=ON \
  -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16'
step build in_root "cmake --build build -j $(nproc) --target telenano telenano_python"
step help in_root 'build/src/app/telenano --help && build/src/app/telenano render --help'
step python in_root 'PYTHONPATH=build/python python3 -c "import telenano, numpy; print(\"import telenano:\", telenano.read_scan(\"synthetic:tips,xres=32,yres=32\")[0].data.shape)"'
step render in_root 'build/src/app/telenano render --surface synthetic:tips,xres=64,yres=64 --view 3d \
  --tip 4.5e-6,4.5e-6,0.3e-6 --force 0,0,5e-8 --out /tmp/fresh.png --size 320x240
  head -c 4 /tmp/fresh.png | tail -c 3 | grep -qx PNG || { echo "/tmp/fresh.png is not a PNG"; exit 1; }
  echo "render: a $(stat -c %s /tmp/fresh.png)-byte PNG"'
# What the test suite runs beside the compiler: the GUI tests' X server, the
# network-namespace tools, the converter bridge, and clang's libFuzzer and
# sanitizer runtimes (a one-line fuzz target, built and run once).
step test-tools in_root 'for t in xvfb-run xauth Xvfb ip tc iptables gwyddion clang++ clang-format-14 idlc; do
    command -v $t >/dev/null || { echo "missing: $t"; exit 1; }; done
  python3 -c "import pytest, matplotlib" || { echo "missing: python3-pytest or python3-matplotlib"; exit 1; }
  printf "%s\n" "#include <cstddef>" "#include <cstdint>" \
    "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }" >/tmp/f.cpp
  clang++ -fsanitize=fuzzer,address,undefined /tmp/f.cpp -o /tmp/f && /tmp/f -runs=1'

if ((full)); then
  # Installed, the two commands need no network; offline, what they open on
  # 127.0.0.1 (DDS, the GUI tests' X servers) meets nothing of this machine's,
  # so the check can run beside the machine's own test run.
  offline=1
  step demo in_root 'TELENANO_HEADLESS=1 bash scripts/demo.sh --out /tmp/demo'
  step tests in_root 'bash scripts/test.sh'
fi
say "passed: on a fresh bookworm minbase the packages install and telenano builds, starts and renders (logs in $logs)"
