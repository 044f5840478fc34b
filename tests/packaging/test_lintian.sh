#!/bin/sh
# test_lintian.sh BUILD_DIR: builds the Debian package with CPack and runs lintian on it; any error or
# warning fails (info tags are printed, not counted). Skips (77) when lintian or dpkg-dev is missing.
set -eu
build="$1"
command -v lintian >/dev/null 2>&1 || { echo "SKIP: lintian is not installed (Debian: lintian)"; exit 77; }
for tool in cpack dpkg-deb dpkg-shlibdeps; do
  command -v "$tool" >/dev/null 2>&1 || { echo "SKIP: $tool is not installed (Debian: dpkg-dev)"; exit 77; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work/out" >"$work/cpack.log" 2>&1 || {
  cat "$work/cpack.log"; echo "FAIL: cpack"; exit 1; }
deb=$(ls "$work"/out/*.deb)
echo "package: $(basename "$deb")"
# lintian warns on stderr when run as root (CI's bare root); that note is not a tag.
lintian --version
if lintian --fail-on error,warning --display-info --tag-display-limit 0 "$deb"; then
  echo "PASS: lintian reports no errors or warnings"
else
  echo "FAIL: lintian reports errors or warnings (see above; 'lintian -i TAG' explains one)"
  exit 1
fi
