#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX licence lines at the top of every source file git tracks.
#
#   ./packaging/spdx-headers.sh           add "SPDX-License-Identifier: MIT" where it is missing
#   ./packaging/spdx-headers.sh --check   list the files without one, exit 1 if there are any
#                                         (the ctest test spdx_headers runs this)
#
# Source files: C++ (*.cpp, *.h, *.hpp, *.cc), CMake (CMakeLists.txt, *.cmake) and shell
# (*.sh, or a "#!" line naming sh or bash). The line is the first one, in the file's own
# comment syntax ("// …" for C++, "# …" for CMake and shell), after the "#!" line if there is
# one. A file that already names a licence this way keeps it: idempotent, run it again after
# adding files or merging.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=add
case "${1:-}" in
  "") ;;
  --check) mode=check ;;
  -h|--help) sed -n '2,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "spdx-headers.sh: unknown argument '$1' (--check or nothing)" >&2; exit 2 ;;
esac
license=MIT
git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1 ||
  { echo "spdx-headers.sh: $root is not a git checkout; it works on the files git tracks" >&2; exit 2; }

# Bash builtins only in the loop: a process per file would make the check slow.
missing=()
while IFS= read -r -d '' f; do
  [ -f "$root/$f" ] && [ ! -L "$root/$f" ] || continue  # deleted in the work tree, or a link
  l1="" l2=""
  { IFS= read -r -n 256 l1 || true; IFS= read -r -n 256 l2 || true; } <"$root/$f" 2>/dev/null
  case "$f" in
    *.cpp|*.h|*.hpp|*.cc) m="//" ;;
    CMakeLists.txt|*/CMakeLists.txt|*.cmake|*.sh) m="#" ;;
    *) if [[ "$l1" =~ ^\#!.*[/\ ](ba)?sh([[:space:]]|$) ]]; then m="#"; else continue; fi ;;
  esac
  spdx="^$m SPDX-License-Identifier: [^[:space:]]"
  [[ "$l1" =~ $spdx || "$l2" =~ $spdx ]] && continue
  if [ "$mode" = check ]; then missing+=("$f"); continue; fi
  tmp=$(mktemp "$root/$f.spdx.XXXXXX")
  if [[ "$l1" == '#!'* ]]; then
    { printf '%s\n' "$l1" "$m SPDX-License-Identifier: $license"; tail -n +2 "$root/$f"; } >"$tmp"
  else
    { printf '%s\n' "$m SPDX-License-Identifier: $license"; cat "$root/$f"; } >"$tmp"
  fi
  chmod --reference="$root/$f" "$tmp"
  mv "$tmp" "$root/$f"
  echo "added: $f"
done < <(git -C "$root" ls-files -z)

if [ "$mode" = check ]; then
  if [ ${#missing[@]} -gt 0 ]; then
    echo "Source files without an SPDX-License-Identifier line at the top (run ./packaging/spdx-headers.sh):"
    printf '  %s\n' "${missing[@]}"
    exit 1
  fi
  echo "every tracked source file has an SPDX-License-Identifier line"
fi
