#!/usr/bin/env bash
# Builds the .deb with CPack, unpacks it with dpkg -x into a temporary root, and runs the
# installed executables from there with no build tree on the library path: the package is
# self-contained. Exit 77 (skipped) where dpkg is absent.
set -euo pipefail
build=$1
command -v dpkg-deb >/dev/null && command -v dpkg-shlibdeps >/dev/null || { echo "dpkg tools absent: skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB -B "$work/out" >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/out/*.deb)
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
dpkg-deb --info "$deb" | grep -E '^ (Package|Version|Depends):'
if dpkg-deb --field "$deb" Depends | grep -qi qwt; then echo "FAIL: the package depends on a Qwt package"; exit 1; fi
dpkg -x "$deb" "$work/root"
for f in usr/bin/hsmc-cli usr/share/applications/io.github.hsmclab.HsmcLab.desktop \
         usr/share/metainfo/io.github.hsmclab.HsmcLab.metainfo.xml usr/share/man/man1/hsmc-cli.1 \
         usr/share/man/man1/hsmc-lab.1 usr/share/hsmc-lab/presets/pendubot-paper-k1-0.01.json; do
  [ -e "$work/root/$f" ] || { echo "FAIL: $f missing from the package"; exit 1; }
done
cd "$work"  # nowhere near the build tree
env -u LD_LIBRARY_PATH "$work/root/usr/bin/hsmc-cli" --version
env -u LD_LIBRARY_PATH "$work/root/usr/bin/hsmc-cli" run --controller hrfsmc --duration 0.2 --csv "$work/t.csv" >/dev/null
rows=$(($(wc -l <"$work/t.csv") - 1))
[ "$rows" -eq 201 ] || { echo "FAIL: expected 201 rows from the packaged hsmc-cli, got $rows"; exit 1; }
if [ -x "$work/root/usr/bin/hsmc-lab" ]; then
  if env -u LD_LIBRARY_PATH ldd "$work/root/usr/bin/hsmc-lab" | grep -E 'not found|/build|\.cache/hsmc-lab'; then
    echo "FAIL: hsmc-lab resolves a library outside the package"; exit 1
  fi
  env -u LD_LIBRARY_PATH QT_QPA_PLATFORM=offscreen "$work/root/usr/bin/hsmc-lab" --help >/dev/null
fi
echo "package OK: installed hsmc-cli ran $rows samples from $work/root"
