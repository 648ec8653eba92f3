#!/bin/sh
# SPDX-License-Identifier: MIT
# make-comparison.sh — refresh the tables of comparison.md from `hsmc-cli compare`.
#
#   resources/help/make-comparison.sh [PATH/TO/hsmc-cli]      (default build/bin/hsmc-cli)
#
# Every table of the page follows a line "Made by `hsmc-cli compare --plant P …`"; this runs that
# command for each such P and puts the table it writes in place of the old one. The prose around
# the tables is left as written: read the new numbers and mend the "What it says" paragraphs by
# hand. tests/cli/tst_cli_compare.cpp fails while a table differs from the command's output or
# from `hsmc-cli run` of its controllers, or lacks a controller the lab knows — run this then.
set -eu
cli=${1:-build/bin/hsmc-cli}
page="$(dirname "$0")/comparison.md"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for plant in $(grep -o '^Made by `hsmc-cli compare --plant [a-z0-9-]*' "$page" | awk '{ print $NF }'); do
    "$cli" compare --plant "$plant" --out "$tmp/$plant" --no-svg --quiet > /dev/null
    grep '^|' "$tmp/$plant/comparison.md" > "$tmp/table"
    awk -v marker="Made by \`hsmc-cli compare --plant $plant " -v table="$tmp/table" '
        index($0, marker) == 1 { print; inside = 1; next }
        inside && /^\|/ { if (!done) { while ((getline line < table) > 0) print line; done = 1 } next }
        inside && done { inside = 0 }
        { print }' "$page" > "$tmp/page"
    cp "$tmp/page" "$page"
done
