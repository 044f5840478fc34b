#!/bin/sh
# test_deb.sh BUILD_DIR APP_ID: builds the Debian package with CPack, unpacks it into a scratch root
# (dpkg -x, no root needed), checks its desktop integration files, and runs the installed
# lodestone-cli demo from there, far from the build tree.
set -eu
build="$1"
app_id="$2"
for tool in cpack dpkg-deb dpkg-shlibdeps; do
  command -v "$tool" >/dev/null 2>&1 || { echo "SKIP: $tool is not installed (Debian: dpkg-dev)"; exit 77; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work/out" >"$work/cpack.log" 2>&1 || {
  cat "$work/cpack.log"; echo "FAIL: cpack"; exit 1; }
deb=$(ls "$work"/out/*.deb)
echo "package: $(basename "$deb")"
dpkg-deb --field "$deb" Package Version Depends
dpkg-deb --field "$deb" Depends | grep -q "libqt6" || { echo "FAIL: Depends has no Qt libraries (shlibdeps)"; exit 1; }
dpkg-deb -x "$deb" "$work/root"
for f in usr/bin/lodestone usr/bin/lodestone-cli \
         usr/share/applications/$app_id.desktop usr/share/metainfo/$app_id.metainfo.xml \
         usr/share/icons/hicolor/scalable/apps/$app_id.svg usr/share/icons/hicolor/48x48/apps/$app_id.png \
         usr/share/man/man1/lodestone-cli.1.gz usr/share/man/man1/lodestone.1.gz \
         usr/share/doc/lodestone/copyright usr/share/doc/lodestone/changelog.gz \
         usr/share/lodestone/demo.lodestone; do
  [ -e "$work/root/$f" ] || { echo "FAIL: the package lacks /$f"; exit 1; }
done
cd "$work"
QT_QPA_PLATFORM=offscreen "$work/root/usr/bin/lodestone-cli" demo --out "$work/demo" >"$work/demo.log" 2>&1 || {
  cat "$work/demo.log"; echo "FAIL: the installed lodestone-cli demo failed"; exit 1; }
[ -s "$work/demo/demo.lodestone" ] || { echo "FAIL: the installed demo wrote no project"; exit 1; }
QT_QPA_PLATFORM=offscreen "$work/root/usr/bin/lodestone-cli" evaluate "$work/root/usr/share/lodestone/demo.lodestone" --json >"$work/eval.json"
grep -q '"mean_m"' "$work/eval.json" || { echo "FAIL: evaluate on the installed demo site printed no mean_m"; exit 1; }
echo "PASS: package installs and its lodestone-cli runs"
