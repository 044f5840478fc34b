#!/bin/sh
# validate.sh TOOL ARGS...: runs a validator, or exits 77 (CTest's skip) when it is not installed.
tool="$1"
if ! command -v "$tool" >/dev/null 2>&1; then
  echo "SKIP: $tool is not installed (Debian: desktop-file-utils / appstream)"
  exit 77
fi
exec "$@"
