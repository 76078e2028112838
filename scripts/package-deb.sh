#!/usr/bin/env bash
# Makes the Debian package: configures build-deb/ for the prefix /usr (the plugin beside
# Debian's ParaView plugins, the libraries in the multiarch folder, the Python package in
# /usr/lib/python3/dist-packages), builds it without tests, runs cpack, and checks the
# .deb unpacked into a temporary folder with the install.tree checks (Testing/Install/test_deb.sh,
# also the ctest install.deb).
#   bash scripts/package-deb.sh [build folder]    (HT_JOBS: parallel jobs, default nproc)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-deb}"
jobs="${HT_JOBS:-$(nproc 2>/dev/null || echo 2)}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
  -DHT_BUILD_TESTING=OFF -DHT_BUILD_BENCH=OFF >"$build.log" 2>&1 ||
  { tail -n 30 "$build.log"; echo "package-deb: configure failed (log: $build.log)"; exit 1; }
cmake --build "$build" -j "$jobs" >>"$build.log" 2>&1 ||
  { grep -E "error|Error" "$build.log" | head -n 30; echo "package-deb: build failed (log: $build.log)"; exit 1; }
rm -f "$build"/harmonictransfer_*.deb
(cd "$build" && cpack -G DEB) >>"$build.log" 2>&1 ||
  { tail -n 30 "$build.log"; echo "package-deb: cpack failed (log: $build.log)"; exit 1; }
deb="$(ls "$build"/harmonictransfer_*.deb)"
dpkg-deb --info "$deb"

# The checks of the install.tree test, on the package's files unpacked elsewhere.
bash "$root/Testing/Install/test_deb.sh" "$deb" "$build/deb-check"
echo "package-deb: $deb"
