#!/usr/bin/env bash
# MR-Compare Studio's one entry point: installs what is missing (Debian packages listed in
# tools/debian-packages.txt), configures and builds incrementally, then runs what you asked for.
#
#   ./mrc demo [ARGS]    build, then run the main job on the built-in sample
#   ./mrc test [ARGS]    build, then run the whole test suite (ARGS go to ctest, e.g. -R Ply)
#   ./mrc build          install and build only
#   ./mrc bench [ARGS]   build, then run the benchmarks in tests/bench
#   ./mrc studio [FILES] build, then open the desktop studio
#   ./mrc clean          remove the build folder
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
    exec "$BUILD_DIR/bin/mrcompare" demo --out "$ROOT/build/demo" "$@"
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
  clean)
    rm -rf "$BUILD_DIR"
    ;;
  help|-h|--help)
    sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
    ;;
  *)
    die "unknown command '$command' (see ./mrc help)"
    ;;
esac
