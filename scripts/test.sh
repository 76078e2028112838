#!/usr/bin/env bash
# Quick start, command 2: set up (install, configure, build) and run every test.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
cd "$root/build"
ctest --output-on-failure -j 2 --timeout 600
# The same code under AddressSanitizer + UndefinedBehaviorSanitizer, and a short fuzz run.
bash "$root/scripts/test-sanitizers.sh"
