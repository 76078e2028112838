#!/usr/bin/env bash
# harmonic-transfer transfer's correspondence options:
#   a lopsided solid and its similarity copy (40 degrees about a tilted axis, scale 1.3,
#   moved): --align moments and the default (icp) recover the similarity (report.json's
#   correspondence: scale, rotation) and give the target the source's frame carried over
#   (frame angle ~0, frames_agree);
#   --align none, --frame world with --target-frame-rotation 0,0,30 on the same shape: one
#   warning on stderr and the 30 degrees in report.json;
#   --source-patches and --target-locked-patches reach their shape;
#   bad landmark files and conflicting options: one error line, exit 1, nothing written.
set -eu
cli="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

/usr/bin/python3 - "$work" <<'PY'
import math, sys
import numpy as np
work = sys.argv[1]
# A box 2 x 1.2 x 0.8 bent by quadratic terms: three different spreads, and skewed along
# each axis so that the third moments settle the axes' signs.
n, size = 6, (2.0, 1.2, 0.8)
index, points, faces = {}, [], []
def vertex(g):
    if g not in index:
        index[g] = len(points)
        points.append([g[k] * size[k] / n - size[k] / 2 for k in range(3)])
    return index[g]
for axis in range(3):
    for side in (0, n):
        for i in range(n):
            for j in range(n):
                sq = []
                for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    g = [0, 0, 0]
                    g[axis], g[(axis + 1) % 3], g[(axis + 2) % 3] = side, i + di, j + dj
                    sq.append(vertex(tuple(g)))
                if side:
                    faces += [(sq[0], sq[1], sq[2]), (sq[0], sq[2], sq[3])]
                else:
                    faces += [(sq[0], sq[2], sq[1]), (sq[0], sq[3], sq[2])]
P = np.array(points)
x, y, z = P[:, 0].copy(), P[:, 1].copy(), P[:, 2].copy()
P[:, 0] = x + 0.25 * y * y
P[:, 1] = y + 0.3 * z * z + 0.1 * x * x
P[:, 2] = z + 0.08 * x * x
def write(path, Q):
    with open(path, "w") as f:
        for p in Q:
            f.write("v %.17g %.17g %.17g\n" % tuple(p))
        for t in faces:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))
write(work + "/shape.obj", P)
axis = np.array([1.0, 2.0, 0.5]); axis /= np.linalg.norm(axis)
a = math.radians(40.0)
K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
R = np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K
write(work + "/copy.obj", 1.3 * P @ R.T + np.array([0.7, -1.2, 2.5]))
np.savetxt(work + "/rotation.txt", R)
# The structure: a small octahedron inside.
octa = np.array([[0.2, 0, 0], [-0.2, 0, 0], [0, 0.2, 0], [0, -0.2, 0], [0, 0, 0.15], [0, 0, -0.15]])
with open(work + "/structure.obj", "w") as f:
    for p in octa:
        f.write("v %g %g %g\n" % tuple(p))
    for t in ((0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)):
        f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))
PY

common=(--structure "$work/structure.obj" --map harmonic --target-vertices 1500 --frames 2)

check_report() { # report, expected angle, agree (1/0), check the similarity (1/0)
  /usr/bin/python3 - "$@" "$work/rotation.txt" <<'PY'
import json, sys
import numpy as np
report, angle, agree, similarity, rotation = sys.argv[1], float(sys.argv[2]), sys.argv[3] == "1", sys.argv[4] == "1", sys.argv[5]
c = json.load(open(report))["correspondence"]
for key in ("align", "source_frame", "target_frame", "alignment_rotation", "alignment_scale",
            "frame_angle_deg", "frame_warning_deg", "frames_agree", "source_frame_rule", "target_frame_rule"):
    assert key in c, "report.json's correspondence has no " + key
assert len(c["source_frame"]) == 9 and len(c["target_frame"]) == 9
assert abs(c["frame_angle_deg"] - angle) < 1e-3, "frame angle %g, expected %g" % (c["frame_angle_deg"], angle)
assert c["frames_agree"] == agree, c
if similarity:
    R = np.array(c["alignment_rotation"]).reshape(3, 3)
    err = np.abs(R - np.loadtxt(rotation).T).max()
    assert err < 1e-6, "alignment rotation off by %g" % err
    assert abs(c["alignment_scale"] - 1 / 1.3) < 1e-6, c["alignment_scale"]
    Fs, Ft = np.array(c["source_frame"]).reshape(3, 3), np.array(c["target_frame"]).reshape(3, 3)
    assert np.abs(Ft - Fs @ R).max() < 1e-6, "the target frame is not the source's carried over"
print("report ok:", c["align"], c["frame_angle_deg"], c["target_frame_rule"])
PY
}

for align in moments icp; do
  "$cli" transfer --source "$work/shape.obj" --target "$work/copy.obj" --align "$align" \
    "${common[@]}" --output "$work/out_$align" 2>"$work/err_$align.txt" >/dev/null
  if grep -q "disagree" "$work/err_$align.txt"; then
    echo "FAIL: --align $align warned about the frames:"; cat "$work/err_$align.txt"; exit 1
  fi
  check_report "$work/out_$align/report.json" 0 1 1
done
# The default is icp.
grep -q '"align": "icp"' "$work/out_icp/report.json"

# One shape, the target's frame turned by hand: the warning and the 30 degrees.
"$cli" transfer --source "$work/shape.obj" --target "$work/shape.obj" --align none \
  --frame world --target-frame-rotation 0,0,30 "${common[@]}" --output "$work/out_turned" 2>"$work/err_turned.txt" >/dev/null
if [ "$(grep -c "harmonic-transfer: warning: .*disagree by 30 degrees" "$work/err_turned.txt")" -ne 1 ]; then
  echo "FAIL: expected one warning for frames 30 degrees apart:"; cat "$work/err_turned.txt"; exit 1
fi
check_report "$work/out_turned/report.json" 30 0 0

# Labels for one shape: the source's own partition given back as its labels, the target's
# labels locked (all free here); the report says whose labels were the user's.
"$cli" parameterize --input "$work/shape.obj" --output "$work/param" --map harmonic --target-vertices 1500 >/dev/null 2>&1
triangles=$(grep -c '^f ' "$work/shape.obj")
yes -- -1 | head -n "$triangles" >"$work/free.txt"
"$cli" transfer --source "$work/shape.obj" --target "$work/copy.obj" --source-patches "$work/param/patches.vtp" \
  --target-locked-patches "$work/free.txt" "${common[@]}" --output "$work/out_labels" >/dev/null 2>"$work/err_labels.txt"
/usr/bin/python3 - "$work/out_labels/report.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["correspondence"]
assert c["user_labels_source"] is True and c["user_labels_target"] is False, c
assert c["source_partition_method"] == "user labels", c
assert c["target_partition_method"] != "user labels", c
assert c["target_frame_rule"] == "aligned", c
print("labels ok")
PY

# Bad input: one error line, exit 1, no output folder.
printf '0,0,0\n1,0,0\n0,1,0\n' >"$work/three.csv"
printf '0,0,0\n1,0,0\n0,1,0\n0,0,1\n' >"$work/four.csv"
printf '0,0,0\n1,0,0\n' >"$work/two.csv"
printf '0,0,0\n1,1,1\n2,2,2\n' >"$work/line.csv"
printf '0,0,0\n1,nan,0\n0,1,0\n' >"$work/nan.csv"
expect_error() { # name, message, arguments...
  local name="$1" message="$2"; shift 2
  if "$cli" "$@" --output "$work/bad_$name" 2>"$work/bad_$name.txt" >/dev/null; then
    echo "FAIL: $name: exit 0"; exit 1
  fi
  if [ "$(wc -l <"$work/bad_$name.txt")" -ne 1 ] || ! grep -q "error: .*$message" "$work/bad_$name.txt"; then
    echo "FAIL: $name: expected one error line with '$message', got:"; cat "$work/bad_$name.txt"; exit 1
  fi
  if [ -e "$work/bad_$name" ]; then
    echo "FAIL: $name: the output folder was created"; exit 1
  fi
}
shapes=(transfer --source "$work/shape.obj" --target "$work/copy.obj" "${common[@]}")
expect_error count "3 and 4 points" "${shapes[@]}" --align landmarks --source-landmarks "$work/three.csv" --target-landmarks "$work/four.csv"
expect_error two "at least 3" "${shapes[@]}" --align landmarks --source-landmarks "$work/two.csv" --target-landmarks "$work/two.csv"
expect_error line "one line" "${shapes[@]}" --align landmarks --source-landmarks "$work/three.csv" --target-landmarks "$work/line.csv"
expect_error nan "nan.csv', line 2" "${shapes[@]}" --align landmarks --source-landmarks "$work/nan.csv" --target-landmarks "$work/three.csv"
expect_error missing "needs --source-landmarks" "${shapes[@]}" --align landmarks
expect_error stray "go with --align landmarks" "${shapes[@]}" --source-landmarks "$work/three.csv"
expect_error unknown "--align must be" "${shapes[@]}" --align magic
expect_error target_frame "go with --align none" "${shapes[@]}" --align moments --target-frame world
expect_error search "target's frame cannot follow" "${shapes[@]}" --align none --frame search
expect_error patches_both "exclude each other" "${shapes[@]}" --target-patches a.txt --target-locked-patches b.txt
echo "transfer correspondence: ok"
