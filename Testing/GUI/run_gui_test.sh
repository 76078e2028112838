#!/usr/bin/env bash
# Starts the real ParaView GUI under Xvfb with the plugin on PV_PLUGIN_PATH and runs a
# journey script of this folder inside it, which writes its result (first line "ok") and
# its screenshots into OUT_DIR.
#   run_gui_test.sh PLUGIN_DIR OUT_DIR SCRIPT
set -u
plugin_dir="$1"
out_dir="$2"
script="$3"
here="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$out_dir"
result="$out_dir/gui_result.txt"
rm -f "$result"
export PV_PLUGIN_PATH="$plugin_dir"
export HT_PLUGIN="$plugin_dir/HarmonicTransfer.so"
export HT_SOURCE_DIR="$here/../.."
export HT_GUI_RESULT="$result"
export HT_GUI_DIR="$here"
# One BLAS thread: on a loaded machine OpenBLAS's threads spin in sched_yield while CHOLMOD
# waits for them, which made the map optimization minutes instead of seconds.
export OPENBLAS_NUM_THREADS=1
# A fresh settings folder, so the user's own ParaView settings do not interfere.
export HOME="$out_dir/home"
mkdir -p "$HOME"
# --dr: ParaView reads no settings, and so does not open its Welcome dialog, which 5.11
# shows on a fresh profile from a timer; the dialog is modal, and a script that loads a
# state (LoadState first deletes the views, which runs the event loop) waits for it to be
# closed (docs/troubleshooting.md).
# The scripts (gui_journey.py) end the application themselves once the event loop has
# repainted the window and they have grabbed it: no --exit, which would quit before.
timeout 180 bash "$here/../../scripts/xvfb-run-retry.sh" paraview --dr --script="$here/$script" \
  >"$out_dir/gui_stdout.txt" 2>&1
status=$?
if [ ! -f "$result" ]; then
  echo "the GUI script did not run to its end (paraview exit status $status, 124: timed out):"
  tail -n 30 "$out_dir/gui_stdout.txt"
  exit 1
fi
cat "$result"
[ "$(head -n 1 "$result")" = ok ]
