#!/bin/sh
# The desktop integration files are what the desktop's own tools accept: the menu entry
# (desktop-file-validate), the AppStream metainfo (appstreamcli validate), the MIME types
# (update-mime-database into a scratch folder, which must then map *.mrcproj and *.mrcstudy).
# Usage: SOURCE_DIR WORK_DIR. Skipped (MRC-SKIPPED) where a tool is not installed.
set -eu
desktop=$1/resources/desktop
work=$2
for tool in desktop-file-validate appstreamcli update-mime-database; do
    command -v "$tool" > /dev/null || { echo "MRC-SKIPPED: $tool is not installed (desktop-file-utils, appstream, shared-mime-info)"; exit 0; }
done
out=$(desktop-file-validate "$desktop/org.mrcompare.Studio.desktop" 2>&1) || { echo "$out"; exit 1; }
[ -z "$out" ] || { echo "desktop-file-validate: $out"; exit 1; }
appstreamcli validate --no-net "$desktop/org.mrcompare.Studio.metainfo.xml" || exit 1
rm -rf "$work"
mkdir -p "$work/packages"
cp "$desktop/mrcompare-mime.xml" "$work/packages/mrcompare.xml"
update-mime-database "$work" || exit 1
grep -q "application/x-mrcompare-project:\*.mrcproj" "$work/globs2" || { echo "no *.mrcproj glob"; exit 1; }
grep -q "application/x-mrcompare-study:\*.mrcstudy" "$work/globs2" || { echo "no *.mrcstudy glob"; exit 1; }
grep -q "^MimeType=application/x-mrcompare-project;application/x-mrcompare-study;" "$desktop/org.mrcompare.Studio.desktop" ||
    { echo "the studio does not handle both types"; exit 1; }
echo "the desktop entry, the metainfo and the MIME types validate"
