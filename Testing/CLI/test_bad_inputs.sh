#!/usr/bin/env bash
# The CLI on bad input: a non-zero exit, one line naming the problem, nothing written.
set -u
cli="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

expect_failure() { # name, expected text in stderr, command...
  local name="$1" pattern="$2"
  shift 2
  local out="$work/out-$name"
  if "$@" --output "$out" >"$work/stdout" 2>"$work/stderr"; then
    echo "FAIL $name: exit status 0"; failures=$((failures + 1)); return
  fi
  if ! grep -qi -- "$pattern" "$work/stderr"; then
    echo "FAIL $name: stderr does not mention '$pattern':"; cat "$work/stderr"; failures=$((failures + 1)); return
  fi
  if [ -d "$out" ] && [ -n "$(ls -A "$out")" ]; then
    echo "FAIL $name: files were written to $out:"; ls -A "$out"; failures=$((failures + 1)); return
  fi
  echo "ok   $name: $(grep -i -- "$pattern" "$work/stderr" | head -n 1)"
}

# A cube surface with one face missing: open, 4 boundary edges.
cat >"$work/open.obj" <<'OBJ'
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 3 2
f 1 4 3
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
OBJ
: >"$work/empty.obj"
cp "$work/open.obj" "$work/open.xyz"
printf 'this is not a mesh\n' >"$work/garbage.stl"
# Two disjoint tetrahedra: two components.
cat >"$work/two.obj" <<'OBJ'
v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
v 5 0 0
v 6 0 0
v 5 1 0
v 5 0 1
f 1 3 2
f 1 2 4
f 2 3 4
f 3 1 4
f 5 7 6
f 5 6 8
f 6 7 8
f 7 5 8
OBJ

expect_failure open "open: 4 boundary edges" "$cli" parameterize --input "$work/open.obj"
expect_failure empty "is empty" "$cli" parameterize --input "$work/empty.obj"
expect_failure missing "no such file" "$cli" parameterize --input "$work/does-not-exist.obj"
expect_failure garbage "no mesh" "$cli" parameterize --input "$work/garbage.stl"
expect_failure components "2 connected components" "$cli" parameterize --input "$work/two.obj"
expect_failure extension "unknown extension" "$cli" parameterize --input "$work/open.xyz"
expect_failure option "unknown option" "$cli" parameterize --input "$work/open.obj" --bogus 1
expect_failure number "expects an integer" "$cli" parameterize --input "$work/open.obj" --target-vertices many

# A closed ellipsoid-like surface to use as a valid shape: a cube made of 12 triangles.
cat >"$work/cube.obj" <<'OBJ'
v 0 0 0
v 2 0 0
v 2 1 0
v 0 1 0
v 0 0 1.5
v 2 0 1.5
v 2 1 1.5
v 0 1 1.5
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
OBJ
# User labels: wrong count, out-of-range values, a missing patch.
printf '0\n1\n' >"$work/short.txt"
for k in 1 2 3 4 5 6 7 8 9 10 11 12; do echo 9; done >"$work/range.txt"
printf '1\n1\n0\n0\n1\n1\n0\n0\n2\n2\n3\n3\n' >"$work/missing.txt"
expect_failure patches_count "2 labels for 12 input cells" "$cli" parameterize --input "$work/cube.obj" --patches "$work/short.txt"
expect_failure patches_range "the value 9 on cell 0, expected 0..5" "$cli" parameterize --input "$work/cube.obj" --patches "$work/range.txt"
expect_failure patches_missing "is missing" "$cli" parameterize --input "$work/cube.obj" --patches "$work/missing.txt"
# ... and a valid user labelling is taken unchanged.
printf '5\n5\n4\n4\n3\n3\n0\n0\n2\n2\n1\n1\n' >"$work/labels.txt"
if "$cli" parameterize --input "$work/cube.obj" --patches "$work/labels.txt" --output "$work/labelled" >/dev/null 2>&1 &&
  /usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1])); assert r['patch_triangle_counts']==[2]*6, r" \
    "$work/labelled/report.json"; then
  echo "ok   patches_valid: user labels used"
else
  echo "FAIL patches_valid"; failures=$((failures + 1))
fi
# A transfer whose target fails validation names the target.
expect_failure transfer_target "target" "$cli" transfer --source "$work/cube.obj" --structure "$work/cube.obj" --target "$work/open.obj"
expect_failure transfer_missing "needs --structure" "$cli" transfer --source "$work/cube.obj" --target "$work/cube.obj"
# A surface whose self-intersection repair trips one of TetGen's assertions (found by the
# fuzzer): a one-line error, not an abort of the whole process. The short-edge collapse
# after the repair takes the surface down to too few triangles for a layout (a clear
# error too); with the collapse off it reaches TetGen's assertion as before.
corpus="$(dirname "${BASH_SOURCE[0]}")/../Fuzz/corpus"
expect_failure tetgen_assertion "TetGen failed an internal check" "$cli" parameterize \
  --input "$corpus/regression-tetgen-assertion.obj" --repair-self-intersections --short-edge-fraction 0
expect_failure tetgen_assertion_collapsed "too few triangles" "$cli" parameterize \
  --input "$corpus/regression-tetgen-assertion.obj" --repair-self-intersections

[ "$failures" -eq 0 ] || { echo "$failures failures"; exit 1; }
