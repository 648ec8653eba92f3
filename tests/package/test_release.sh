#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# test_release.sh VERSION RELEASE_DIR CHANGELOG_MD: the release history agrees with the CMake
# project version. Read here independently of packaging/cmake/HsmcRelease.cmake, which made
# RELEASE_DIR/changelog and the metainfo from CHANGELOG_MD when the build was configured.
set -euo pipefail
version=$1
dir=$2
md=$3
fail() { echo "FAIL: $*"; exit 1; }
if [ -s "$dir/release-check.txt" ]; then
  cat "$dir/release-check.txt"
  fail "packaging/CHANGELOG.md does not read as the format at its top says (above)"
fi
md_versions=$(sed -n 's/^## \([0-9][0-9.]*\) .*/\1/p' "$md")
deb_versions=$(sed -n 's/^hsmc-lab (\([^)]*\)) .*/\1/p' "$dir/changelog")
xml_versions=$(sed -n 's/.*<release version="\([^"]*\)".*/\1/p' "$dir/io.github.hsmclab.HsmcLab.metainfo.xml")
echo "CMake: $version; CHANGELOG.md:" $md_versions "; Debian changelog:" $deb_versions "; AppStream:" $xml_versions
[ "$(printf '%s\n' "$md_versions" | sed -n 1p)" = "$version" ] ||
  fail "packaging/CHANGELOG.md's top release is not $version (CMakeLists.txt): add a '## $version — in progress, DATE' section"
[ "$(printf '%s\n' "$deb_versions" | sed -n 1p)" = "$version" ] || fail "the Debian changelog's top entry is not $version"
[ "$(printf '%s\n' "$xml_versions" | sed -n 1p)" = "$version" ] || fail "the AppStream metainfo's first release is not $version"
[ "$md_versions" = "$deb_versions" ] || fail "the Debian changelog does not list the same releases as CHANGELOG.md"
[ "$md_versions" = "$xml_versions" ] || fail "the AppStream releases are not those of CHANGELOG.md"
# Newest first: each release is older than the one above it.
[ "$(printf '%s\n' "$md_versions" | sort -t. -k1,1nr -k2,2nr -k3,3nr)" = "$md_versions" ] ||
  fail "CHANGELOG.md's releases are not newest first"
if long=$(awk 'length > 80 && !/^ -- / { printf "%d: %s\n", NR, $0 }' "$dir/changelog") && [ -n "$long" ]; then
  fail "Debian changelog lines over 80 characters: $long"
fi
echo "release history OK: $version on top of" $(printf '%s\n' "$md_versions" | wc -l) "releases"
