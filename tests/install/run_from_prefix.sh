#!/bin/sh
# Installs the build into a fresh prefix and runs the product from there as an installed copy
# runs: relative RPATHs, plugins found beside the binaries without MRC_PLUGIN_PATH, nothing
# loaded from the build tree (checked by ldd and by the folders the plugin loader searched),
# then `mrcompare demo` and a studio screenshot from the prefix. Usage: BUILD_DIR PREFIX.
set -eu
build=$(cd "$1" && pwd)
mkdir -p "$2"
prefix=$(cd "$2" && pwd)
# The prefix may lie inside the build tree (ctest's tmp): a path under it is the prefix's, not the build's.
outside_prefix() { grep -vF "$prefix" || true; }
fail() { echo "install: $*" >&2; exit 1; }
rm -rf "$prefix"
"${CMAKE:-cmake}" --install "$build" --prefix "$prefix" > "$prefix.install.log" 2>&1 || fail "cmake --install failed (see $prefix.install.log)"
unset MRC_PLUGIN_PATH LD_LIBRARY_PATH

for file in "$prefix"/bin/* "$prefix"/lib/*.so* "$prefix"/lib/mrcompare/plugins/*.so; do
    [ -f "$file" ] || continue
    case "$file" in *.json) continue ;; esac
    deps=$(ldd "$file" 2>&1) || true
    echo "$deps" | outside_prefix | grep -F "$build" && fail "$file loads a library from the build tree"
    echo "$deps" | grep "not found" && fail "$file: a library is missing"
done
readelf -d "$prefix/bin/mrcompare" | grep -E "RUNPATH|RPATH" | grep -qF '$ORIGIN' || fail "mrcompare's RUNPATH is not relative"

work="$prefix/run"
mkdir -p "$work"
cd "$work"
"$prefix/bin/mrcompare" plugins > plugins.txt 2>&1 || fail "mrcompare plugins failed: $(cat plugins.txt)"
grep -q "mrc_format_pts" plugins.txt || fail "the pts plugin was not found from the prefix: $(cat plugins.txt)"
outside_prefix < plugins.txt | grep -F "$build" && fail "the plugin loader searched the build tree"
"$prefix/bin/mrcompare" demo --out "$work/demo" > demo.txt 2>&1 || fail "mrcompare demo failed: $(tail -5 demo.txt)"
grep -q "error against the ground truth" demo.txt || fail "the demo did not register: $(tail -5 demo.txt)"
"$prefix/bin/mrcompare-studio" --screenshot "$work/studio.png" "$work/demo/scan.ply" "$work/demo/reconstruction.ply" > studio.txt 2>&1 ||
    fail "the studio's screenshot failed: $(tail -5 studio.txt)"
[ -s "$work/studio.png" ] || fail "no studio screenshot"
"$prefix/bin/mrcompare-xr" --version > /dev/null || fail "mrcompare-xr does not start"
[ -f "$prefix/share/doc/mrcompare/README.md" ] && [ -f "$prefix/share/doc/mrcompare/evaluation.md" ] || fail "the docs are not installed"
for f in applications/org.mrcompare.Studio.desktop metainfo/org.mrcompare.Studio.metainfo.xml mime/packages/mrcompare.xml \
    icons/hicolor/scalable/apps/org.mrcompare.Studio.svg icons/hicolor/48x48/apps/org.mrcompare.Studio.png \
    icons/hicolor/256x256/apps/org.mrcompare.Studio.png man/man1/mrcompare.1 man/man1/mrcompare-eval-viewpoints.1 \
    bash-completion/completions/mrcompare; do
    [ -f "$prefix/share/$f" ] || fail "share/$f is not installed"
done
# The completion offers the commands at each level.
out=$(bash -c ". '$prefix/share/bash-completion/completions/mrcompare'; COMP_WORDS=(mrcompare eval re); COMP_CWORD=2; _mrcompare; echo \${COMPREPLY[*]}")
[ "$out" = "render" ] || fail "the bash completion offers '$out' for 'mrcompare eval re'"
echo "installed into $prefix: the demo and the studio run from it"
