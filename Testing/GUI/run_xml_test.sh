#!/usr/bin/env bash
# Plays a QtTesting XML script of this folder (hand-written clicks on the real menus, buttons,
# file dialogs and toolbars) in the real ParaView GUI under Xvfb, with the plugin on
# PV_PLUGIN_PATH, and compares the active view with a baseline image at the end:
#   run_xml_test.sh PLUGIN_DIR OUT_DIR SCRIPT.xml BASELINE.png|- THRESHOLD
# paraview --test-script plays the clicks; playback stops and paraview exits non-zero when a
# widget is missing, disabled or a <pqcheck> of a widget's property fails, and when the view
# differs from the baseline by more than THRESHOLD (--test-baseline, vtkTesting's error at
# 300x300; the test image and the difference stay in OUT_DIR). The script's last events run
# a check of the pipeline in the GUI's Python shell, which writes OUT_DIR/gui_result.txt
# (first line "ok"). The test passes when all three agree. BASELINE "-": no comparison at the
# end (the script's own <pqcompareview> elements compare the view where they stand, against
# Baseline/; QtTesting plays on after such a failure, so the log is searched for it).
# The baselines depend on the filters' results (the map optimization, the checkerboard's
# cut): after a change that moves them on purpose, look at OUT_DIR's test images
# (xml_parameterize.png, xml_morph_t0.png, xml_morph_t1.png, xml_transfer.png; *.diff.png: the
# difference)
# and copy them into Testing/GUI/Baseline.
set -u
plugin_dir="$1"
out_dir="$2"
script="$3"
baseline="$4"
threshold="$5"
here="$(cd "$(dirname "$0")" && pwd)"
case "$script" in /*) ;; *) script="$here/$script" ;; esac
root="$(cd "$here/../.." && pwd)"
rm -rf "$out_dir"
mkdir -p "$out_dir"
result="$out_dir/gui_result.txt"
export PV_PLUGIN_PATH="$plugin_dir"
export HT_SOURCE_DIR="$root"
export HT_GUI_RESULT="$result"
export HT_GUI_DIR="$here"
export OPENBLAS_NUM_THREADS=1 # as run_gui_test.sh
# A fresh settings folder; --dr: no settings read, so no Welcome dialog (run_gui_test.sh).
export HOME="$out_dir/home"
mkdir -p "$HOME"
log="$out_dir/gui_stdout.txt"
# $PARAVIEW_DATA_ROOT in the XML is the repository; $PARAVIEW_TEST_ROOT is OUT_DIR.
compare=()
[ "$baseline" != - ] && compare=(--test-baseline="$here/Baseline/$baseline")
timeout 170 bash "$root/scripts/xvfb-run-retry.sh" paraview --dr --data-directory="$root" \
  --test-directory="$out_dir" --baseline-directory="$here/Baseline" --test-script="$script" \
  "${compare[@]}" --test-threshold="$threshold" --exit >"$log" 2>&1
status=$?
failed=0
if [ "$status" -ne 0 ]; then
  echo "paraview exited with status $status (1: a click or check of $script failed, or the view differs from the baseline; 124: timed out):"
  grep -v "^\s*$" "$log" | tail -n 25
  failed=1
fi
# Failures that QtTesting reports but plays on after (a <pqcompareview>), and Python errors.
if grep -q "FAILED\|Traceback" "$log"; then
  echo "the log reports a failure:"
  grep -B2 -A8 "FAILED\|Traceback" "$log" | head -n 40
  failed=1
fi
if [ -f "$result" ]; then
  cat "$result"
  [ "$(head -n 1 "$result")" = ok ] || failed=1
else
  echo "the check in the GUI's Python shell did not run (no $result): the clicks stopped before it"
  failed=1
fi
image_errors="$(grep -o 'name="ImageError"[^>]*>[^<]*' "$log" | sed 's/.*>//' | tr '\n' ' ')"
[ -n "$image_errors" ] && echo "image errors against the baselines: $image_errors(threshold $threshold)"
exit "$failed"
