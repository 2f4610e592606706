#!/bin/sh
# The headset mode's Windows build, as far as this Linux machine can check it: every xr/src file
# that a Windows build compiles (the WGL platform and the named-pipe studio link instead of GLX and
# the Unix socket) is compiled for Windows with MinGW-w64 (-fsyntax-only, warnings as errors)
# against the same header-only and header parts of the libraries. Nothing runs: there is no
# Windows machine or Windows OpenXR runtime here.
#   windows_sources_compile.sh SOURCE_DIR GENERATED_DIR SHIM_DIR QT_HEADERS EIGEN_DIR OPENCV_DIR
set -eu
src=$1 generated=$2 shim=$3 qt=$4 eigen=$5 opencv=$6
compiler=$(command -v x86_64-w64-mingw32-g++-posix || true)
if [ -z "$compiler" ]; then
  echo "MRC-SKIPPED: no MinGW-w64 compiler (Debian package g++-mingw-w64-x86-64-posix)"
  exit 0
fi
# Only the libraries' own folders, never /usr/include itself (its Linux headers would shadow MinGW's).
rm -rf "$shim" && mkdir -p "$shim"
for dir in /usr/include/openxr /usr/include/epoxy /usr/include/nlohmann /usr/include/CLI "$eigen/Eigen" "$opencv/opencv2" \
           "$qt/QtCore" "$qt/QtGui"; do
  [ -d "$dir" ] || { echo "missing headers: $dir"; exit 1; }
  ln -s "$dir" "$shim/$(basename "$dir")"
done
files=$(ls "$src"/xr/src/*.cpp | grep -v -e '/platform_glx.cpp$' -e '/studio_socket_posix.cpp$')
jobs=$(nproc 2>/dev/null || echo 2)
# One compiler per file, as many at once as there are cores; a file that fails is named.
if echo "$files" | xargs -P "$jobs" -I{} sh -c '"$0" -std=c++20 -fsyntax-only -Wall -Werror -I"$1/xr/src" -I"$1/xr/include" \
     -I"$1/core/include" -I"$2" -isystem "$3" -isystem "$3/QtCore" -isystem "$3/QtGui" "{}" || { echo "FAILED for Windows: {}"; exit 255; }' \
     "$compiler" "$src" "$generated" "$shim"; then
  echo "$(echo "$files" | wc -w) headset-mode sources compile for Windows (MinGW-w64, syntax only)"
else
  exit 1
fi
