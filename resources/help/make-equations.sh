#!/bin/sh
# SPDX-License-Identifier: MIT
# make-equations.sh — typeset the help pages' equations, once, from their LaTeX sources.
#
#   resources/help/equations/NAME.tex  ──latex──► NAME.dvi ──dvisvgm──►  resources/help/equations/NAME.svg
#
# Each NAME.tex holds the body of one display (LaTeX maths, as between \[ and \]); preamble.tex
# holds the document class, packages and macros they share. The pages show them with
# ![readable text](equations/NAME.svg), and ui/widgets/CMakeLists.txt compiles every SVG into the
# help resources. The build never runs this script: the SVGs are committed. Run it after editing
# or adding a .tex file, look at the page in the lab (Help, F1), and commit the .tex and the .svg.
#
# Needs Debian's texlive-latex-base and dvisvgm (apt-get install texlive-latex-base dvisvgm).
# Glyphs become SVG paths (--no-fonts), so the SVGs need no TeX font at run time and Qt's SVG
# image plugin (libqt6svg6) draws them; the box is the ink's exact extent plus a 1.5 pt margin.
# Units are TeX points at 12 pt type: the help browser scales each equation to its text size.
#
# Idempotent: the same sources give byte-identical SVGs — dvisvgm writes no date, and the glyph
# definitions, which it emits in no fixed order, are sorted — and a file is replaced only when its
# content changes, so a second run rewrites nothing. An SVG whose .tex is gone is removed.
# Usage: resources/help/make-equations.sh [NAME ...]   (default: every equation)
set -eu

here=$(cd "$(dirname "$0")" && pwd)
dir="$here/equations"
for tool in latex dvisvgm; do
  command -v "$tool" >/dev/null 2>&1 || {
    echo "make-equations.sh: '$tool' not found; apt-get install texlive-latex-base dvisvgm" >&2
    exit 1
  }
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT INT TERM

if [ $# -gt 0 ]; then
  names="$*"
else
  names=""
  for src in "$dir"/*.tex; do
    base=$(basename "$src" .tex)
    [ "$base" = preamble ] || names="$names $base"
  done
  # Orphans: an SVG without its source.
  for svg in "$dir"/*.svg; do
    [ -e "$svg" ] || continue
    base=$(basename "$svg" .svg)
    [ -e "$dir/$base.tex" ] || { rm -f -- "$svg"; echo "removed equations/$base.svg (no $base.tex)"; }
  done
fi

# dvisvgm writes one glyph definition per line between <defs> and </defs>, in an order that
# changes from run to run; sorting them makes the file a function of its source alone.
sort_defs() {
  awk '
    $0 == "<defs>"  { print; inside = 1; next }
    $0 == "</defs>" { close(sorter); inside = 0; print; next }
    inside          { sorter = "LC_ALL=C sort"; print | sorter; next }
    { print }' "$1" >"$1.sorted"
  mv "$1.sorted" "$1"
}

changed=0
for name in $names; do
  src="$dir/$name.tex"
  [ -f "$src" ] || { echo "make-equations.sh: no $src" >&2; exit 1; }
  {
    cat "$dir/preamble.tex"
    printf '%s\n' '\begin{document}' '\['
    cat "$src"
    printf '%s\n' '\]' '\end{document}'
  } >"$work/$name.tex"
  (cd "$work" && latex -interaction=nonstopmode -halt-on-error "$name.tex" >"$name.out" 2>&1) || {
    echo "make-equations.sh: LaTeX failed on equations/$name.tex:" >&2
    grep -A4 '^!' "$work/$name.out" >&2 || tail -20 "$work/$name.out" >&2
    exit 1
  }
  dvisvgm --no-fonts --exact-bbox --bbox=1.5pt --precision=3 --optimize --verbosity=1 \
    --output="$work/$name.svg" "$work/$name.dvi" >"$work/$name.svg.log" 2>&1 || {
    echo "make-equations.sh: dvisvgm failed on equations/$name.tex:" >&2
    cat "$work/$name.svg.log" >&2
    exit 1
  }
  sort_defs "$work/$name.svg"
  if ! cmp -s "$work/$name.svg" "$dir/$name.svg"; then
    cp "$work/$name.svg" "$dir/$name.svg"
    echo "wrote equations/$name.svg"
    changed=$((changed + 1))
  fi
done
echo "make-equations.sh: $changed of $(echo "$names" | wc -w) equations changed"
