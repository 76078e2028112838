#!/usr/bin/env bash
# The install.deb test (Testing/Install/CMakeLists.txt) and the last step of
# scripts/package-deb.sh: unpacks the .deb with dpkg-deb -x into a temporary folder (no
# root, nothing installed) and checks its tree with the install.tree checks
# (test_install_tree.sh with HT_CHECK_PREFIX): the plugin, found in Debian's ParaView plugin
# folder, loads in pvpython and makes a proxy; the Python package imports from
# dist-packages and runs a filter; the CLI parameterizes Data/blob.vtp; our libraries come
# from the unpacked tree; run paths are relative; a find_package consumer builds and runs.
#   test_deb.sh DEB WORK_DIR [BUILT_PLUGIN]
# With BUILT_PLUGIN (the plugin of the build that runs the test), exits 77 (ctest: skipped)
# when DEB is missing or older than it: the package is made by scripts/package-deb.sh, not
# by the build that runs the tests.
set -euo pipefail
deb="$1"
work="$2"
built_plugin="${3:-}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
if [ -n "$built_plugin" ]; then
  if [ ! -f "$deb" ]; then
    echo "install.deb skipped: no $deb (make it with: bash scripts/package-deb.sh)"
    exit 77
  fi
  if [ "$deb" -ot "$built_plugin" ]; then
    echo "install.deb skipped: $deb is older than this build's plugin (remake it with: bash scripts/package-deb.sh)"
    exit 77
  fi
fi
fail() { echo "install.deb FAILED: $*"; exit 1; }
rm -rf "$work"
mkdir -p "$work/root"
dpkg-deb --field "$deb" Package Version Architecture Depends
dpkg-deb -x "$deb" "$work/root" || fail "dpkg-deb -x"
multiarch="$(dpkg-architecture -qDEB_HOST_MULTIARCH)"
# Where Debian's ParaView keeps its plugins: the same folder below /usr.
paraview_plugins="$(cd /usr && ls -d lib/"$multiarch"/paraview-*/plugins 2>/dev/null | head -n 1)"
[ -n "$paraview_plugins" ] || fail "no Debian ParaView plugin folder /usr/lib/$multiarch/paraview-*/plugins on this machine"
plugin="$paraview_plugins/HarmonicTransfer/HarmonicTransfer.so"
[ -f "$work/root/usr/$plugin" ] || fail "the package has no /usr/$plugin (its plugin: $(cd "$work/root" && find . -name HarmonicTransfer.so))"
HT_CHECK_PREFIX="$work/root/usr" HT_WORK_DIR="$work/check" \
  HT_PVPYTHON="${HT_PVPYTHON:-$(command -v pvpython)}" HT_CMAKE="${HT_CMAKE:-$(command -v cmake)}" \
  HT_CXX="${HT_CXX:-$(command -v c++)}" HT_SURFACE="$root/Data/blob.vtp" HT_INSTALL_BINDIR=bin \
  HT_INSTALL_PLUGIN="$plugin" HT_INSTALL_PYTHON=lib/python3/dist-packages \
  bash "$here/test_install_tree.sh" || fail "the unpacked package's checks"
echo "install.deb ok: $deb"
