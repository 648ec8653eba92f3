#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# lintian-check.sh DEB: Debian's package checker on a built .deb, as the package test and
# `bootstrap.sh package` run it. Fails (exit 1) on any error, warning or info tag that the
# package's own overrides (packaging/deb/lintian-overrides, installed where lintian reads it) do
# not silence, and on an override without a comment that says why. Pedantic and experimental
# tags are Debian's opinions on style, not defects: not shown.
set -euo pipefail
deb=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
command -v lintian >/dev/null || { echo "FAIL: lintian is not installed (./packaging/bootstrap.sh test installs it)"; exit 1; }

# Each override needs its reason: a comment line right above it (or above a group of them).
for f in "$here"/lintian-overrides*; do
  awk -v file="$(basename "$f")" '
       /^[[:space:]]*#/ { reason = 1; next }
       /^[[:space:]]*$/ { reason = 0; next }
       { if (!reason) { printf "FAIL: %s: an override without a reason (a comment above it): %s\n", file, $0; bad = 1 } }
       END { exit bad }' "$f"
done

# The tags are on standard output; standard error has lintian's own complaints (and, as root,
# "running with root privileges is not recommended!", which says nothing about the package).
status=0
errors=$(mktemp)
trap 'rm -f "$errors"' EXIT
out=$(lintian --no-cfg --ignore-lintian-env --display-info --fail-on error,warning,info \
        --tag-display-limit 0 "$deb" 2>"$errors") || status=$?
if [ "$status" -ne 0 ] || [ -n "$out" ]; then
  printf '%s\n' "$out"
  grep -v '^running with root privileges is not recommended!$' "$errors" || true
  echo "FAIL: lintian is not silent on $(basename "$deb") (exit $status); fix the package or add an override with its reason to packaging/deb/lintian-overrides"
  exit 1
fi
echo "lintian: $(basename "$deb") clean ($(lintian --print-version))"
