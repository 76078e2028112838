#!/usr/bin/env bash
# The filters in `mpiexec -n 2 pvbatch`: no hang, no crash; rank 0 holds the whole result,
# equal to the serial run's counts and ranges, and rank 1 holds empty outputs
# (docs/parallel.md). Usage: run_parallel_test.sh PLUGIN DATA_DIR OUT_DIR
set -u
plugin="$1"
data="$2"
out="$3"
here="$(cd "$(dirname "$0")" && pwd)"
xvfb="$here/../../scripts/xvfb-run-retry.sh"
rm -rf "$out"
mkdir -p "$out"
# Open MPI refuses to run as root without these; both are harmless otherwise.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi_flags=(--oversubscribe)
if mpiexec --version 2>&1 | grep -qi "open mpi"; then
  [ "$(id -u)" = 0 ] && mpi_flags+=(--allow-run-as-root)
fi

start=$(date +%s)
if ! timeout 120 bash "$xvfb" pvbatch --symmetric "$here/parallel_pipeline.py" "$plugin" "$data" "$out/serial" \
    >"$out/serial.log" 2>&1; then
  echo "the serial pvbatch run failed:"; tail -n 20 "$out/serial.log"; exit 1
fi
if ! timeout 180 bash "$xvfb" mpiexec "${mpi_flags[@]}" -n 2 pvbatch --symmetric "$here/parallel_pipeline.py" \
    "$plugin" "$data" "$out/parallel" >"$out/parallel.log" 2>&1; then
  echo "mpiexec -n 2 pvbatch failed or hung (timeout 180 s):"; tail -n 30 "$out/parallel.log"; exit 1
fi
echo "serial + parallel runs: $(( $(date +%s) - start )) s"
if grep -q "ERROR" "$out/parallel.log"; then
  echo "errors in the parallel run:"; grep -A3 "ERROR" "$out/parallel.log" | head -n 20; exit 1
fi
/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
serial = json.load(open(os.path.join(out, "serial", "rank0_of1.json")))
r0 = json.load(open(os.path.join(out, "parallel", "rank0_of2.json")))
r1 = json.load(open(os.path.join(out, "parallel", "rank1_of2.json")))
failures = []
assert r0["size"] == 2 and r1["size"] == 2, "not a 2-rank run"
print("inputs: blob points on rank 0 / 1:", r0["blob_input_points"], r1["blob_input_points"],
      "; sphere pieces:", r0["sphere_input_points"], r1["sphere_input_points"])
if r1["sphere_input_points"] == 0:
    failures.append("the Sphere source was not distributed: the merge of pieces was not exercised")
for key, want in serial.items():
    if not isinstance(want, dict):
        continue
    got, other = r0[key], r1[key]
    print(f"{key}: serial {want['points']} points {want['cells']} cells; rank 0 {got['points']} / {got['cells']};"
          f" rank 1 {other['points']} / {other['cells']}")
    if other["points"] != 0 or other["cells"] != 0:
        failures.append(f"{key}: rank 1 is not empty")
    if got["points"] == 0:
        failures.append(f"{key}: rank 0 is empty")
    if key.startswith("blob"):
        # One piece on rank 0, the same input as the serial run: the same result.
        for field in ("points", "cells"):
            if got[field] != want[field]:
                failures.append(f"{key}: {field} {got[field]} on rank 0, {want[field]} serial")
        # The optimized map (docs/decisions.md section 25) is converged, not exact: its
        # interior positions agree to about 1e-7 between runs whose BLAS (CHOLMOD's
        # factorization) uses other thread counts, as under mpiexec. u, v, w's ranges are
        # the patches' fixed values.
        for name, tol in (("u", 1e-9), ("v", 1e-9), ("w", 1e-9), ("Checkerboard", 1e-5)):
            if name in want and any(abs(a - b) > tol for a, b in zip(got.get(name, [9, 9]), want[name])):
                failures.append(f"{key}: {name} range {got.get(name)} on rank 0, {want[name]} serial")
    elif key == "sphere_boundary":
        # The pieces merged back into the serial surface: TetGen keeps it (-Y), so the
        # boundary has the serial run's triangles.
        if got["cells"] != want["cells"]:
            failures.append(f"{key}: {got['cells']} boundary triangles on rank 0, {want['cells']} serial")
    else:
        # Pieces merged: the same closed surface, the map valid (vertex order may differ).
        for name in ("u", "v", "w"):
            if name in want:
                lo, hi = got.get(name, [9, -9])
                if not (-2e-2 < lo < 1e-6 and 1 - 1e-6 < hi < 1 + 2e-2):
                    failures.append(f"{key}: {name} range [{lo}, {hi}] on rank 0")
if failures:
    print("FAILED:", "; ".join(failures))
    sys.exit(1)
print("parallel run ok")
PY
