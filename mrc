#!/usr/bin/env bash
# MR-Compare Studio's one entry point: installs what is missing (Debian packages listed in
# tools/debian-packages.txt), configures and builds incrementally, then runs what you asked for.
#
#   ./mrc demo [ARGS]    build, run the main job on the built-in sample, then open it in the studio
#   ./mrc test [ARGS]    build, then run the whole test suite (ARGS go to ctest, e.g. -R Ply)
#   ./mrc build          install and build only
#   ./mrc bench [ARGS]   build, then run the benchmarks in tests/bench
#   ./mrc studio [FILES] build, then open the desktop studio
#   ./mrc fuzz [T] [S]   build the libFuzzer targets (clang) and fuzz target T (default: all) S seconds each
#   ./mrc package [--check] build the Debian package (build/release/mrcompare_*.deb); --check installs it
#                        into a clean Debian 12 root (debootstrap) and runs the demo and the studio there
#   ./mrc clean          remove the build folders
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
BUILD_DIR="${MRC_BUILD_DIR:-$ROOT/build/release}"
PACKAGES_FILE="$ROOT/tools/debian-packages.txt"
JOBS="${MRC_JOBS:-$(nproc 2>/dev/null || echo 2)}"

say() { printf '\033[1m[mrc]\033[0m %s\n' "$*" >&2; }
die() { printf '[mrc] error: %s\n' "$*" >&2; exit 1; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"
  elif command -v sudo >/dev/null 2>&1; then sudo "$@"
  else die "installing packages needs root: run as root or install sudo"
  fi
}

install_packages() {
  [ -f "$PACKAGES_FILE" ] || die "missing $PACKAGES_FILE"
  command -v dpkg-query >/dev/null 2>&1 || die "this script installs with apt on Debian 12; install the packages in $PACKAGES_FILE by hand"
  local missing=()
  while read -r package; do
    package="${package%%#*}"; package="${package//[[:space:]]/}"
    [ -n "$package" ] || continue
    if [ "$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null)" != "install ok installed" ]; then
      missing+=("$package")
    fi
  done < "$PACKAGES_FILE"
  [ ${#missing[@]} -eq 0 ] && return 0
  say "installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  as_root apt-get update -qq
  as_root apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

configure() {
  if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
    local generator=()
    command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
    say "configuring $BUILD_DIR"
    cmake -S "$ROOT" -B "$BUILD_DIR" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
}

build() {
  install_packages
  configure
  say "building (${JOBS} jobs)"
  cmake --build "$BUILD_DIR" --parallel "$JOBS"
}

# GUI and GL tests need a display; without one, run under a virtual X server.
with_display() {
  if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then "$@"
  elif command -v xvfb-run >/dev/null 2>&1; then xvfb-run -a -s "-screen 0 1920x1080x24" "$@"
  else die "no display and no xvfb-run (apt-get install xvfb)"
  fi
}

command="${1:-help}"
[ $# -gt 0 ] && shift
case "$command" in
  demo)
    build
    demo_dir="$ROOT/build/demo"
    status=0
    "$BUILD_DIR/bin/mrcompare" demo --out "$demo_dir" "$@" || status=$?
    # The report of that registration (HTML with pictures, and PDF), as `mrcompare report` makes it.
    if [ "$status" -eq 0 ] && [ -f "$demo_dir/registration.json" ]; then
      "$BUILD_DIR/bin/mrcompare" report "$demo_dir/registration.json" --html "$demo_dir/report.html" \
        --pdf "$demo_dir/report.pdf" || status=$?
    fi
    # The study's analysis on a simulated study (its report says on page 1 that the data are simulated).
    if [ "$status" -eq 0 ]; then
      "$BUILD_DIR/bin/mrcompare" study simulate --out "$demo_dir/simulated.mrcstudy" && \
        "$BUILD_DIR/bin/mrcompare" study report "$demo_dir/simulated.mrcstudy" --html "$demo_dir/study-report.html" \
          --pdf "$demo_dir/study-report.pdf" 2>/dev/null || status=$?
      [ "$status" -eq 0 ] && echo "  study report (simulated participants): $demo_dir/study-report.pdf"
    fi
    # Then the studio with the sample reconstruction and scan as a user's files arrive (not yet
    # registered), where there is a display; MRC_NO_STUDIO=1 skips it.
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${MRC_NO_STUDIO:-}" ] && [ -f "$demo_dir/registration.json" ]; then
      say "opening the studio with the sample (close its window to finish)"
      echo "  In the studio: the Registration tab on the right, Run registration; the verdict says how well (cm);"
      echo "  Export transform... and Report... write the anchored JSON and the PDF."
      "$BUILD_DIR/bin/mrcompare-studio" "$demo_dir/reconstruction.ply" "$demo_dir/scan.ply" || true
    else
      say "no display here: to register the sample in the studio, on a desktop run"
      echo "  $BUILD_DIR/bin/mrcompare-studio $demo_dir/reconstruction.ply $demo_dir/scan.ply"
      echo "  (the Registration tab on the right, Run registration; or see the registration placed:"
      echo "   xvfb-run -a $BUILD_DIR/bin/mrcompare-studio --screenshot view.png --transform $demo_dir/registration.json FILES)"
    fi
    exit "$status"
    ;;
  test)
    build
    say "running the test suite"
    with_display ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$JOBS" "$@"
    ;;
  build)
    build
    ;;
  bench)
    build
    for benchmark in "$BUILD_DIR"/bin/mrc_bench_*; do
      say "$(basename "$benchmark")"
      "$benchmark" "$@"
    done
    ;;
  studio)
    build
    exec "$BUILD_DIR/bin/mrcompare-studio" "$@"
    ;;
  fuzz)
    install_packages
    FUZZ_DIR="$ROOT/build/fuzz"
    if [ ! -f "$FUZZ_DIR/CMakeCache.txt" ]; then
      say "configuring $FUZZ_DIR (clang, ASan + UBSan + libFuzzer)"
      flags="-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer -g"
      CC=clang CXX=clang++ cmake -S "$ROOT" -B "$FUZZ_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DMRC_BUILD_FUZZERS=ON -DMRC_BUILD_TESTS=OFF -DMRC_BUILD_STUDIO=OFF -DMRC_BUILD_XR=OFF \
        -DMRC_BUILD_BENCHMARKS=OFF -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
        -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
        -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
    fi
    cmake --build "$FUZZ_DIR" --parallel "$JOBS"
    targets="${1:-all}"; seconds="${2:-60}"
    [ "$targets" = all ] && targets="$(cd "$ROOT/tests/fuzz/corpus" && ls)"
    mkdir -p "$FUZZ_DIR/crashes"
    status=0
    for target in $targets; do
      # Work on a copy of the committed corpus; crashers land in build/fuzz/crashes/ (copy each one
      # into tests/fuzz/corpus/<target>/ once fixed, so ctest replays it forever).
      work="$FUZZ_DIR/corpus/$target"; mkdir -p "$work"; cp -n "$ROOT/tests/fuzz/corpus/$target"/* "$work"/ 2>/dev/null || true
      say "fuzzing $target for ${seconds} s"
      "$FUZZ_DIR/bin/fuzz_$target" -max_total_time="$seconds" -rss_limit_mb=4096 -malloc_limit_mb=2048 \
        -artifact_prefix="$FUZZ_DIR/crashes/$target-" -print_final_stats=1 "$work" 2>&1 | tail -n 12 || status=1
    done
    exit $status
    ;;
  package)
    check=0
    [ "${1:-}" = "--check" ] && check=1
    build
    say "packaging (CPack, dependencies by dpkg-shlibdeps)"
    rm -f "$BUILD_DIR"/mrcompare_*.deb
    (cd "$BUILD_DIR" && cpack -G DEB >/dev/null) || die "cpack failed (see $BUILD_DIR/_CPack_Packages)"
    deb="$(ls "$BUILD_DIR"/mrcompare_*.deb)"
    echo "$deb"
    [ "$check" = 1 ] || exit 0
    # The package in a fresh Debian 12 root: apt pulls what it depends on from Debian, then the
    # demo, the plugins, the headset program and a studio screenshot run from /usr.
    command -v debootstrap >/dev/null 2>&1 || { as_root apt-get update -qq; as_root apt-get install -y -qq debootstrap >/dev/null; }
    # debootstrap once into a pristine root (kept); every check works on a fresh copy of it.
    pristine="$ROOT/build/package-check/debian12"
    check_root="$ROOT/build/package-check/root"
    started=$(date +%s)
    if [ ! -x "$pristine/usr/bin/apt-get" ]; then
      say "making a clean Debian 12 root with debootstrap (minbase) in $pristine"
      as_root rm -rf "$pristine"
      as_root debootstrap --variant=minbase bookworm "$pristine" http://deb.debian.org/debian >/dev/null || die "debootstrap failed"
    fi
    as_root rm -rf "$check_root"
    as_root cp -a "$pristine" "$check_root"
    as_root mount -t proc proc "$check_root/proc"
    trap 'as_root umount "$check_root/proc" 2>/dev/null || true' EXIT
    as_root cp "$deb" "$check_root/tmp/"
    in_root() { as_root chroot "$check_root" /usr/bin/env DEBIAN_FRONTEND=noninteractive HOME=/root sh -c "$1"; }
    say "apt-get install ./$(basename "$deb") in the clean root"
    in_root "apt-get update -qq && apt-get install -y -qq /tmp/$(basename "$deb") >/tmp/install.log 2>&1 || { tail -20 /tmp/install.log; exit 1; }" ||
      die "the package did not install in a clean Debian 12"
    in_root "cd /tmp && mrcompare demo --out /tmp/demo >/tmp/demo.log 2>&1 && grep 'error against the ground truth' /tmp/demo.log" ||
      die "the demo failed in the clean root"
    in_root "mrcompare plugins | grep -q mrc_format_pts && mrcompare-xr --version >/dev/null && test -f /usr/share/man/man1/mrcompare.1" ||
      die "the plugins, mrcompare-xr or the man pages are missing in the clean root"
    in_root "apt-get install -y -qq xvfb xauth >/dev/null 2>&1 && xvfb-run -a mrcompare-studio --screenshot /tmp/studio.png /tmp/demo/scan.ply /tmp/demo/reconstruction.ply" ||
      die "the studio did not start in the clean root"
    # The headset simulator as the active runtime's stand-in: a scripted passthrough preview.
    in_root "echo '{\"keyframes\": [{\"frame\": 0, \"head\": {\"position\": [0, 1.6, 0]}}], \"events\": [{\"frame\": 10, \"type\": \"request_exit\"}]}' > /tmp/script.json &&
             MRC_XR_SIM_SCRIPT=/tmp/script.json MRC_XR_SIM_WINDOW=off MRC_XR_SIM_EYE_SIZE=64x64 MRC_XR_SIM_REFRESH_HZ=unpaced \
             xvfb-run -a mrcompare-xr --simulator | grep 'Passthrough by XR_FB_passthrough, 11 frames'" ||
      die "the headset simulator did not run in the clean root"
    as_root cp "$check_root/tmp/studio.png" "$ROOT/build/package-check/studio.png"
    say "the package installs into a clean Debian 12 and runs there ($(( $(date +%s) - started )) s); the studio's screenshot is build/package-check/studio.png"
    ;;
  clean)
    rm -rf "$BUILD_DIR" "$ROOT/build/fuzz"
    ;;
  help|-h|--help)
    sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'
    ;;
  *)
    die "unknown command '$command' (see ./mrc help)"
    ;;
esac
