#!/usr/bin/env bash
# Installs the Debian 12 packages HarmonicTransfer needs (when run as root; otherwise
# prints the apt-get line and stops), then configures and builds into build/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
packages=(cmake g++ make paraview paraview-dev python3-paraview libeigen3-dev libtet1.5-dev
  libsuitesparse-dev libopenblas-dev libgtest-dev xvfb xauth mpi-default-dev
  python3-pil # the GUI tests grab the window (Testing/GUI/gui_journey.py)
  libdouble-conversion-dev liblz4-dev libutfcpp-dev
  libhypre-dev libcgal-dev libgmp-dev libmpfr-dev # AMG solver; self-intersection repair
  clang libclang-rt-14-dev) # clang + libFuzzer: the sanitizer and fuzz run of scripts/test.sh

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "setup: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q || echo "setup: apt-get update failed; trying the install with the current lists"
    apt-get install -y -q --no-install-recommends "${missing[@]}"
  else
    echo "setup: missing Debian packages. Run as root:"
    echo "  apt-get install -y --no-install-recommends ${missing[*]}"
    exit 1
  fi
fi

jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >"$root/build.log" 2>&1 ||
  { tail -n 40 "$root/build.log"; echo "setup: cmake configure failed (log: build.log)"; exit 1; }
cmake --build "$root/build" -j "$jobs" >>"$root/build.log" 2>&1 ||
  { grep -E "error|Error" "$root/build.log" | head -n 40; echo "setup: build failed (log: build.log)"; exit 1; }
echo "setup: built into $root/build"
