#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# test_package.sh BUILD VERSION SOURCE: builds the .deb with CPack, checks it the way Debian would
# (lintian, the freedesktop validators on the installed files, the changelog and the manual pages
# as policy wants them), unpacks it with dpkg -x into a temporary root and runs the installed
# executables from there with no build tree on the library path and no display: the package is
# self-contained. Exit 77 (skipped) where dpkg is absent.
set -euo pipefail
build=$1
version=$2
src=$3
fail() { echo "FAIL: $*"; exit 1; }
command -v dpkg-deb >/dev/null && command -v dpkg-shlibdeps >/dev/null || { echo "dpkg tools absent: skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB -B "$work/out" >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/out/*.deb)
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
[ "$(basename "$deb")" = "hsmc-lab_${version}_$(dpkg --print-architecture).deb" ] ||
  fail "the package is $(basename "$deb"), not hsmc-lab_${version}_$(dpkg --print-architecture).deb"
dpkg-deb --info "$deb" | grep -E '^ (Package|Version|Depends):'
[ "$(dpkg-deb --field "$deb" Version)" = "$version" ] || fail "the package's Version is not $version"
if dpkg-deb --field "$deb" Depends | grep -qi qwt; then fail "the package depends on a Qwt package"; fi

# Debian's checker first: everything policy asks of the files below is among its tags.
bash "$src/packaging/deb/lintian-check.sh" "$deb"

# A private library is not ld.so's business: no maintainer script at all is needed.
mkdir -p "$work/control"
dpkg-deb --control "$deb" "$work/control"
for script in preinst postinst prerm postrm; do
  [ ! -e "$work/control/$script" ] || fail "the package has a $script script: $(tr '\n' ' ' <"$work/control/$script")"
done

dpkg -x "$deb" "$work/root"
doc=usr/share/doc/hsmc-lab
for f in usr/bin/hsmc-cli usr/share/applications/io.github.hsmclab.HsmcLab.desktop \
         usr/share/metainfo/io.github.hsmclab.HsmcLab.metainfo.xml usr/share/man/man1/hsmc-cli.1.gz \
         usr/share/man/man1/hsmc-lab.1.gz "$doc/copyright" "$doc/changelog.gz" \
         usr/share/hsmc-lab/presets/pendubot-paper-k1-0.01.json; do
  [ -e "$work/root/$f" ] || fail "$f missing from the package"
done

# The changelog's top entry is this version; the copyright file names our licence and, when
# Qwt is bundled, Qwt's own (its text quoted from Qwt's source tree).
top=$(zcat "$work/root/$doc/changelog.gz" | sed -n 1p)
[[ "$top" == "hsmc-lab ($version) "* ]] || fail "the changelog starts '$top', not with version $version"
grep -q '^Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/$' "$work/root/$doc/copyright" ||
  fail "the copyright file is not in the machine-readable format"
grep -q '^License: Expat$' "$work/root/$doc/copyright" || fail "the copyright file does not give our licence"
if compgen -G "$work/root/usr/lib/hsmc-lab/qwt/libqwt*" >/dev/null; then
  grep -q '^Files: usr/lib/hsmc-lab/qwt/\*$' "$work/root/$doc/copyright" || fail "the copyright file does not cover the bundled Qwt"
  grep -q '^ *Qwt License$' "$work/root/$doc/copyright" || fail "the copyright file does not quote the Qwt License"
  grep -q 'Version 2.1, February 1999' "$work/root/$doc/copyright" || fail "the copyright file lacks the LGPL 2.1 part of the Qwt License"
fi

# The installed desktop integration passes the freedesktop validators.
desktop-file-validate "$work/root/usr/share/applications/io.github.hsmclab.HsmcLab.desktop" ||
  fail "desktop-file-validate: the installed desktop entry"
appstreamcli validate --no-net --explain "$work/root/usr/share/metainfo/io.github.hsmclab.HsmcLab.metainfo.xml" ||
  fail "appstreamcli validate: the installed metainfo"

cd "$work"  # nowhere near the build tree
headless=(env -u LD_LIBRARY_PATH -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM)
[ "$("${headless[@]}" "$work/root/usr/bin/hsmc-cli" --version)" = "hsmc-cli $version" ] || fail "hsmc-cli --version is not $version"
"${headless[@]}" "$work/root/usr/bin/hsmc-cli" run --controller hrfsmc --duration 0.2 --csv "$work/t.csv" >/dev/null
rows=$(($(wc -l <"$work/t.csv") - 1))
[ "$rows" -eq 201 ] || fail "expected 201 rows from the packaged hsmc-cli, got $rows"
if [ -x "$work/root/usr/bin/hsmc-lab" ]; then
  if env -u LD_LIBRARY_PATH ldd "$work/root/usr/bin/hsmc-lab" | grep -E 'not found|/build|\.cache/hsmc-lab'; then
    fail "hsmc-lab resolves a library outside the package"
  fi
  [ "$("${headless[@]}" "$work/root/usr/bin/hsmc-lab" --version)" = "hsmc-lab $version" ] ||
    fail "the installed hsmc-lab --version does not answer $version without a display"
  usage=$("${headless[@]}" "$work/root/usr/bin/hsmc-lab" --help)
  [[ "$usage" == "Usage: hsmc-lab "* ]] || fail "the installed hsmc-lab --help does not answer without a display"
fi
echo "package OK: $(basename "$deb") lintian-clean; installed hsmc-cli ran $rows samples from $work/root"
