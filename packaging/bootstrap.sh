#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# HSMC Lab set-up: installs what is missing, builds, and runs the lab, its tests or benchmarks.
#
#   ./packaging/bootstrap.sh build     install missing packages, build Qwt once if needed, build
#   ./packaging/bootstrap.sh run [..]  build, then start hsmc-lab (extra arguments go to it)
#   ./packaging/bootstrap.sh test      build, then run the whole test suite with ctest
#   ./packaging/bootstrap.sh bench     build (release), then run the benchmarks
#   ./packaging/bootstrap.sh test --sanitize address|thread
#                                      the tests built with ASan+UBSan (all) or TSan (threaded ones)
#   ./packaging/bootstrap.sh package   build, then make the .deb and .tar.gz (build/packages/)
#   ./packaging/bootstrap.sh fuzz [S]  build the libFuzzer targets with clang, S seconds each (60)
#   ./packaging/bootstrap.sh fuzz --ci each target with a fixed seed and run count (CI), findings printed
#
# Idempotent: a second call with nothing changed only re-checks and takes seconds.
# Environment: QWT_ROOT (a Qt 6 Qwt install to use), HSMC_BUILD_TYPE (default Release),
# XDG_CACHE_HOME (where the Qwt build is cached, default ~/.cache).
set -euo pipefail

verb=${1:-build}
[ $# -gt 0 ] && shift
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="$root/build"
cache="${XDG_CACHE_HOME:-$HOME/.cache}/hsmc-lab"
qwt_version=6.3.0
qwt_tarball="qwt_${qwt_version}.orig.tar.bz2"
qwt_sha256=dcb085896c28aaec5518cbc08c0ee2b4e60ada7ac929d82639f6189851a6129a
# The recipe number names the prefix: a change to how Qwt is built (below) bumps it, so the new
# build goes next to the old one and a build tree that links the old one keeps working.
qwt_recipe=2
qwt_prefix="$cache/qwt-${qwt_version}-qt6-r${qwt_recipe}"
build_type=${HSMC_BUILD_TYPE:-Release}
build_targets=()   # empty: everything

say() { printf '[bootstrap] %s\n' "$*"; }
die() { printf '[bootstrap] error: %s\n' "$*" >&2; exit 1; }

usage() {
  sed -n '3,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"
  elif command -v sudo >/dev/null 2>&1; then sudo "$@"
  else die "need root (or sudo) to run: $*"; fi
}

# Every tool this script, the build and the tests call, on a minimal Debian 12 (the verbs add
# their own: test and package the checkers, fuzz clang).
packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates bzip2 xz-utils file gzip
  qt6-base-dev qt6-base-dev-tools qmake6 qt6-svg-dev libqt6opengl6-dev libqt6svg6 qt6-qpa-plugins
  libgl-dev libeigen3-dev libboost-dev libbenchmark-dev libpagmo-dev
  xvfb xauth fonts-dejavu-core dpkg-dev desktop-file-utils appstream
)
# The package test (and the package verb) run lintian; the style tests run clang-format-14
# (pinned: another version formats differently) on the files git tracks.
checker_packages=(lintian clang-format-14)
# Others install packages on the same machine: wait for dpkg's lock instead of failing.
apt_opts=(-o DPkg::Lock::Timeout=900 -q)

install_missing() {
  local missing=() p
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  say "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  as_root apt-get "${apt_opts[@]}" update || die "apt-get update failed; install by hand: ${missing[*]}"
  as_root apt-get "${apt_opts[@]}" install -y --no-install-recommends "${missing[@]}" ||
    die "apt-get install failed; install by hand: ${missing[*]}"
}

# A Qt 6 build of Qwt that CMake will find without our help (distribution packages).
system_qwt() {
  [ -n "${QWT_ROOT:-}" ] && [ -d "$QWT_ROOT" ] && return 0
  compgen -G '/usr/lib/*/libqwt-qt6.so*' >/dev/null || compgen -G '/usr/lib/libqwt-qt6.so*' >/dev/null ||
    compgen -G '/usr/local/lib/libqwt-qt6.so*' >/dev/null ||
    [ -f /opt/homebrew/lib/qwt.framework/qwt ] || [ -f /usr/local/lib/qwt.framework/qwt ]
}

# The first archive URI in the machine's own apt sources (never a host written here).
debian_uri() {
  local f uri=""
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    uri=$(awk 'BEGIN{IGNORECASE=1} /^URIs:/{for(i=2;i<=NF;i++) if ($i !~ /security/) {print $i; exit}}' "$f")
    [ -n "$uri" ] && break
  done
  if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
    uri=$(awk '$1=="deb" { for(i=2;i<=NF;i++) if ($i ~ /^[a-z+]+:\/\//) { if ($i !~ /security/) {print $i; exit} } }' /etc/apt/sources.list)
  fi
  [ -n "$uri" ] || die "no Debian archive URI in /etc/apt/sources*; build Qwt $qwt_version for Qt 6 by hand and set QWT_ROOT"
  printf '%s\n' "$uri"
}

fetch_qwt_tarball() {
  local dest=$1 work uri
  if [ -f "$cache/$qwt_tarball" ] && echo "$qwt_sha256  $cache/$qwt_tarball" | sha256sum -c --quiet - 2>/dev/null; then
    cp "$cache/$qwt_tarball" "$dest/"; return 0
  fi
  uri=$(debian_uri)
  work=$(mktemp -d)
  mkdir -p "$work/lists/partial" "$work/cache/archives/partial" "$work/dl"
  printf 'deb-src %s sid main\n' "$uri" > "$work/sources.list"
  local opts=(-o "Dir::Etc::SourceList=$work/sources.list" -o Dir::Etc::SourceParts=/dev/null
              -o "Dir::State::Lists=$work/lists" -o "Dir::Cache=$work/cache" -o Acquire::Check-Valid-Until=false
              "${apt_opts[@]}")
  say "fetching Debian's Qwt $qwt_version source package (sid)"
  apt-get "${opts[@]}" update >"$work/update.log" 2>&1 || true
  # apt may fail on the .dsc while the tarball arrives: judge by the tarball and its checksum.
  (cd "$work/dl" && apt-get "${opts[@]}" source --download-only "qwt=$qwt_version-*" >"$work/source.log" 2>&1 ||
    apt-get "${opts[@]}" source --download-only qwt >>"$work/source.log" 2>&1) || true
  if [ ! -f "$work/dl/$qwt_tarball" ]; then
    cat "$work/update.log" "$work/source.log" >&2 || true
    rm -rf "$work"
    die "could not download $qwt_tarball; install a Qt 6 build of Qwt $qwt_version by hand and set QWT_ROOT to its prefix"
  fi
  echo "$qwt_sha256  $work/dl/$qwt_tarball" | sha256sum -c --quiet - ||
    { rm -rf "$work"; die "$qwt_tarball has the wrong sha256; not using it"; }
  mkdir -p "$cache"
  cp "$work/dl/$qwt_tarball" "$cache/" && cp "$work/dl/$qwt_tarball" "$dest/"
  rm -rf "$work"
}

# Qwt as Debian builds a library (dpkg-buildflags with hardening=+all, without -g: the package
# strips it anyway), and its licence kept beside it: the package quotes COPYING in its copyright
# file (packaging/cmake/HsmcInstall.cmake finds it in the prefix).
build_qwt() {
  [ -f "$qwt_prefix/.complete" ] && return 0
  mkdir -p "$cache"
  # Another clone on this machine may be building the same prefix: wait for it, then reuse it.
  exec 9>"$cache/.qwt-build.lock"
  flock 9
  if [ -f "$qwt_prefix/.complete" ]; then exec 9>&-; return 0; fi
  say "building Qwt $qwt_version for Qt 6 into $qwt_prefix (once; about 3 minutes)"
  local work; work=$(mktemp -d)
  fetch_qwt_tarball "$work"
  tar -xjf "$work/$qwt_tarball" -C "$work"
  local src; src=$(find "$work" -maxdepth 1 -type d -name 'qwt*' | head -n1)
  [ -n "$src" ] || die "unexpected layout in $qwt_tarball"
  # qwtconfig.pri sets its own prefix (a command-line value is overridden): edit it.
  sed -i -e "s|^\(\s*QWT_INSTALL_PREFIX\s*=\).*|\1 $qwt_prefix|" \
         -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtDesigner\)|#\1|' \
         -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtExamples\)|#\1|' \
         -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtPlayground\)|#\1|' \
         -e 's|^\(\s*QWT_CONFIG\s*+=\s*QwtTests\)|#\1|' "$src/qwtconfig.pri"
  grep -q "QWT_INSTALL_PREFIX *= *$qwt_prefix" "$src/qwtconfig.pri" || die "could not set the Qwt install prefix"
  rm -rf "$qwt_prefix"
  local cxxflags="" ldflags=""
  if command -v dpkg-buildflags >/dev/null 2>&1; then
    cxxflags=$(export DEB_BUILD_MAINT_OPTIONS=hardening=+all; echo "$(dpkg-buildflags --get CPPFLAGS) $(dpkg-buildflags --get CXXFLAGS)" |
               sed -e 's/\(^\| \)-g\( \|$\)/ /g')
    ldflags=$(DEB_BUILD_MAINT_OPTIONS=hardening=+all dpkg-buildflags --get LDFLAGS)
  fi
  (cd "$src" && qmake6 qwt.pro "QMAKE_CXXFLAGS+=$cxxflags" "QMAKE_LFLAGS+=$ldflags" >/dev/null &&
    make -j"$(nproc)" >"$work/make.log" 2>&1 && make install >>"$work/make.log" 2>&1) ||
    { tail -n 40 "$work/make.log" >&2; die "Qwt build failed (log above)"; }
  cp "$src/COPYING" "$qwt_prefix/COPYING"
  touch "$qwt_prefix/.complete"
  rm -rf "$work"
  exec 9>&-
}

configure_and_build() {
  install_missing
  local hint=()
  if ! system_qwt; then build_qwt; hint=(-DQWT_ROOT="$qwt_prefix"); fi
  local want="$build_type ${hint[*]:-} $*"
  if [ ! -f "$build_dir/CMakeCache.txt" ] || [ "$(cat "$build_dir/.bootstrap-config" 2>/dev/null)" != "$want" ]; then
    # The product's parts are named explicitly so an older cache in build/ cannot leave one out;
    # a verb's own arguments come last and win (the fuzz build turns the GUI off).
    cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" "${hint[@]}" \
      -DHSMC_BUILD_GUI=ON -DHSMC_BUILD_TESTS=ON -DHSMC_BUILD_BENCH=ON "$@"
    printf '%s' "$want" > "$build_dir/.bootstrap-config"
  fi
  cmake --build "$build_dir" -j"$(nproc)" ${build_targets[@]:+--target "${build_targets[@]}"}
}

# A display for the GUI: the user's own, or a virtual one.
with_display() {
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then "$@"
  else say "no display found: starting the lab under Xvfb"; xvfb-run -a -s '-screen 0 1600x1000x24' "$@"; fi
}

run_tests() {
  local sanitize="" extra=()
  while [ $# -gt 0 ]; do
    case "$1" in
      --sanitize) [ $# -ge 2 ] || die "--sanitize needs address or thread"; sanitize=$2; shift 2 ;;
      --sanitize=*) sanitize=${1#--sanitize=}; shift ;;
      *) extra+=("$1"); shift ;;
    esac
  done
  packages+=("${checker_packages[@]}")
  # fuzzylite's command line evaluates the exported .fis/.fll files (tests/io: fuzzy_fuzzylite).
  packages+=(fuzzylite)
  # The cluster test (tests/cluster) starts a private single-node Slurm with its own munged.
  packages+=(slurm-wlm munge)
  case "$sanitize" in
    "") configure_and_build ;;
    address|thread)
      build_dir="$root/build-$sanitize"; build_type=RelWithDebInfo
      configure_and_build -DHSMC_SANITIZE="$sanitize" -DHSMC_BUILD_BENCH=OFF
      export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
      export LSAN_OPTIONS="suppressions=$root/packaging/sanitizers/lsan.supp:print_suppressions=0"
      export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
      export TSAN_OPTIONS="suppressions=$root/packaging/sanitizers/tsan.supp:halt_on_error=1:second_deadlock_stack=1"
      # TSan checks the code that has threads: the bridge and the Monte-Carlo runner. The package
      # and style checks do not depend on how the code was compiled: the normal suite runs them.
      if [ "$sanitize" = thread ]; then extra=(-L threads "${extra[@]}"); else extra=(-LE "package|style" "${extra[@]}"); fi ;;
    *) die "--sanitize takes address or thread, not '$sanitize'" ;;
  esac
  QT_QPA_PLATFORM=offscreen ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" "${extra[@]}"
}

# The fuzz targets (tests/fuzz/fuzz_<t>.cpp), each as name:max_len:ci_runs. max_len: the longest
# input tried, bytes (a little over the largest realistic input of its kind). ci_runs: how many
# inputs `fuzz --ci` runs with -seed=1: about a minute each with ASan + UBSan on the 2-core
# development machine with other work light (load about 2-4): 34-85 s each, 8.5 min in all with
# the build cached; about twice that while two other builds run.
fuzz_targets=(
  parselist:256:3600000 csv:2048:1150000 preset:4096:950000 fuzzygain:4096:800000
  csvpreset:8192:110000 cliopts:4096:260000 labcli:1024:600000 session:8192:40000 simulate:4096:300000
)

# The reproducing input of a finding, printed so that a CI log alone is enough to commit it.
report_finding() {
  local t=$1 file=$2
  printf '\n[fuzz] FINDING in %s: %s (%s bytes)\n' "$t" "$file" "$(wc -c <"$file")"
  printf '[fuzz] commit it as tests/fuzz/regressions/%s/%s (ctest replays it: fuzz_corpus_%s),\n' \
    "$t" "$(basename "$file")" "$t"
  printf '[fuzz] fix the product, and check with: build/tests/replay_%s tests/fuzz/regressions/%s/%s\n' \
    "$t" "$t" "$(basename "$file")"
  printf '[fuzz] reproduce under libFuzzer: build-fuzz/fuzz/fuzz_%s %s\n' "$t" "$file"
  printf '[fuzz] the input, base64 (decode with: base64 -d > %s):\n' "$(basename "$file")"
  base64 -w 76 "$file"
  printf '[fuzz] the input, hex and characters (first 2 KiB):\n'
  head -c 2048 "$file" | od -A d -t x1z -v
}

# fuzz [SECONDS]: each target for SECONDS (default 60), its corpus kept in build-fuzz/.
# fuzz --ci: each target with -seed=1 and its fixed run count, from the seed corpus and the
# regressions only (HSMC_FUZZ_TARGETS="a b" runs only those) (nothing kept from an earlier run), so a finding is the same on every machine
# and a red CI always has an input to reproduce; it prints each finding's input in full.
run_fuzz() {
  local seconds=60 ci=0
  case "${1:-}" in
    --ci) ci=1 ;;
    "") ;;
    *) seconds=$1 ;;
  esac
  packages+=(clang libclang-rt-14-dev)
  install_missing
  build_dir="$root/build-fuzz"
  local spec names=()
  for spec in "${fuzz_targets[@]}"; do names+=("${spec%%:*}"); done
  build_targets=()
  for t in "${names[@]}"; do build_targets+=("fuzz_$t"); done
  CC=clang CXX=clang++ build_type=RelWithDebInfo configure_and_build -DHSMC_SANITIZE=address -DHSMC_BUILD_FUZZ=ON \
    -DHSMC_BUILD_GUI=OFF -DHSMC_BUILD_BENCH=OFF -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
  local t max_len runs status=0 failed=0 ran=0 findings="$build_dir/fuzz-findings" summary=() total_start=$SECONDS
  rm -rf "$findings"
  for spec in "${fuzz_targets[@]}"; do
    IFS=: read -r t max_len runs <<<"$spec"
    # HSMC_FUZZ_TARGETS="cliopts session": only these (to rerun one after a fix).
    if [ -n "${HSMC_FUZZ_TARGETS:-}" ] && [[ " $HSMC_FUZZ_TARGETS " != *" $t "* ]]; then continue; fi
    ran=$((ran + 1))
    mkdir -p "$findings/$t"
    local work="$build_dir/fuzz-corpus/$t" log="$findings/$t.log" args=() start rc=0
    if [ $ci -eq 1 ]; then
      work="$build_dir/fuzz-ci-corpus/$t"; rm -rf "$work"
      args=(-seed=1 -runs="$runs")
      say "fuzzing $t: -seed=1 -runs=$runs -max_len=$max_len"
    else
      args=(-max_total_time="$seconds")
      say "fuzzing $t for ${seconds}s (new crashes go to $findings/$t; copy them into tests/fuzz/regressions/$t)"
    fi
    mkdir -p "$work"
    start=$(date +%s.%N)
    # detect_leaks=0: Qt's one-time allocations (plugins, resources) are not leaks of an input.
    # QT_HASH_SEED=0: Qt's hashes in the same order in every process, so that the same seed takes
    # the same path on every machine.
    QT_HASH_SEED=0 ASAN_OPTIONS=detect_leaks=0:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$build_dir/fuzz/fuzz_$t" "${args[@]}" -max_len="$max_len" -timeout=60 -rss_limit_mb=4096 \
      -print_final_stats=1 -artifact_prefix="$findings/$t/" \
      "$work" "$root/tests/fuzz/corpus/$t" "$root/tests/fuzz/regressions/$t" >"$log" 2>&1 || rc=$?
    local wall execs
    wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
    grep -E '^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==ERROR|SUMMARY|fuzz invariant)' "$log" || true
    summary+=("$(printf '%-10s %9s runs %7s s  %s' "$t" "${execs:-?}" "$wall" "$([ $rc -eq 0 ] && echo ok || echo "FAILED (exit $rc)")")")
    local found=0 file
    for file in "$findings/$t"/*; do
      [ -f "$file" ] || continue
      found=1; report_finding "$t" "$file"
    done
    if [ $rc -ne 0 ] || [ $found -eq 1 ]; then
      status=1; failed=$((failed + 1))
      say "fuzz_$t failed (exit $rc); the end of its log ($log):"
      tail -n 60 "$log"
    fi
  done
  say "fuzzing summary (seed 1 in --ci; wall time per target):"
  printf '  %s\n' "${summary[@]}"
  say "fuzzing took $((SECONDS - total_start)) s in all"
  printf 'fuzz: %d passed, %d failed\n' $((ran - failed)) "$failed"
  [ $status -eq 0 ] || say "a fuzz target found an input that breaks an invariant (above): commit each under tests/fuzz/regressions/<target>/ and fix the product"
  return $status
}

case "$verb" in
  build) configure_and_build ;;
  run)   configure_and_build; with_display "$build_dir/bin/hsmc-lab" "$@" ;;
  test)  run_tests "$@" ;;
  fuzz)  run_fuzz "$@" ;;
  package) packages+=(lintian); configure_and_build
         rm -f "$build_dir/packages"/*.deb "$build_dir/packages"/*.tar.gz
         (cd "$build_dir" && cpack -B "$build_dir/packages" "$@")
         ls -l "$build_dir/packages"/*.deb "$build_dir/packages"/*.tar.gz
         # Debian's checker on what was built, as the package test runs it: silent but for the
         # overrides explained in packaging/deb/lintian-overrides.
         for deb in "$build_dir/packages"/*.deb; do
           bash "$root/packaging/deb/lintian-check.sh" "$deb" || die "lintian: $(basename "$deb") is not clean (above)"
         done ;;
  bench) configure_and_build; "$build_dir/bin/hsmc-bench" "$@" ;;
  -h|--help|help) usage ;;
  *) usage >&2; exit 2 ;;
esac
