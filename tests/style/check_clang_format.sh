#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# check_clang_format.sh SOURCE: fails naming every tracked C++ file that clang-format-14 (Debian
# 12's, pinned: another version formats differently) would change under the repository's
# .clang-format. Fix with: clang-format-14 -i FILE...
set -euo pipefail
src=$1
git -C "$src" ls-files --error-unmatch CMakeLists.txt >/dev/null 2>&1 ||
  { echo "not a git checkout (a source tarball?): no tracked files to check; skipped"; exit 77; }
command -v clang-format-14 >/dev/null ||
  { echo "FAIL: clang-format-14 is not installed (./packaging/bootstrap.sh test installs it)"; exit 1; }
cd "$src"
mapfile -d '' files < <(git ls-files -z -- '*.cpp' '*.h' '*.hpp' '*.cc')
[ ${#files[@]} -gt 0 ] || { echo "FAIL: git lists no C++ file in $src"; exit 1; }
# Only files that exist: a file deleted in the work tree but not yet in the index is no defect.
existing=()
for f in "${files[@]}"; do [ -f "$f" ] && existing+=("$f"); done
status=0
report=$(clang-format-14 --dry-run --Werror "${existing[@]}" 2>&1) || status=$?
if [ "$status" -ne 0 ]; then
  bad=$(printf '%s\n' "$report" | sed -n 's/^\(.*\):[0-9][0-9]*:[0-9][0-9]*: error: .*/\1/p' | sort -u)
  [ -n "$bad" ] || { printf '%s\n' "$report"; echo "FAIL: clang-format-14 failed (exit $status)"; exit 1; }
  echo "Files clang-format-14 would change (fix: clang-format-14 -i FILE...):"
  printf '%s\n' "$bad" | sed 's/^/  /'
  echo "The first differences:"
  printf '%s\n' "$report" | head -n 30
  exit 1
fi
echo "${#existing[@]} C++ files, all formatted as clang-format-14 formats them"
