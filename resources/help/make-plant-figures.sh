#!/bin/bash
# SPDX-License-Identifier: MIT
# Regenerates the help pages' plant figures in resources/help/drawings/ (committed, so the build
# needs none of this): for every plant, the lab's own drawing of it at its built-in case's initial
# state (HRSMC's lane of the animation, cut from the dashboard at 1920×1080 under Xvfb), and the
# built-in case's dashboard (hsmc-lab --export) run to its end. Run it after changing a plant's
# drawing, its default case or the dashboard's layout; needs xvfb-run and ImageMagick.
#   resources/help/make-plant-figures.sh [path/to/hsmc-lab]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lab=${1:-$here/../../build/bin/hsmc-lab}
out=$here/drawings
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export XDG_CONFIG_HOME=$tmp/config XDG_DATA_HOME=$tmp/data
for plant in pendubot cart-double-pendulum cart-pole furuta-pendulum cart-triple-pendulum; do
    # The animation dock sits at the same place for every plant at this screen size: HRSMC's
    # half of it is 212×500 pixels from (1285, 76).
    xvfb-run -a -s "-screen 0 1920x1080x24" bash -c \
        "\"$lab\" --fresh --plant $plant & p=\$!; sleep 6; import -window root \"$tmp/$plant.png\"; kill \$p"
    convert "$tmp/$plant.png" -crop 212x500+1285+76 +repage -strip "$out/$plant.png"
    QT_QPA_PLATFORM=offscreen "$lab" --plant "$plant" --export "$out/$plant-default-case.png" \
        --export-size 920x570 --dpi 90
done
echo "wrote $(ls "$out" | wc -l) figures into $out"
