#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# check_spdx_headers.sh SOURCE: fails naming every tracked source file without an SPDX line at
# its top; packaging/spdx-headers.sh decides what a source file is, and adds the missing lines.
set -euo pipefail
src=$1
git -C "$src" ls-files --error-unmatch CMakeLists.txt >/dev/null 2>&1 ||
  { echo "not a git checkout (a source tarball?): no tracked files to check; skipped"; exit 77; }
exec bash "$src/packaging/spdx-headers.sh" --check
