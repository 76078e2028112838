"""Makes a "real scan" with a few dozen self-intersections from a clean real mesh: a small
bump of a few dozen vertices, at the thinnest wall found, is pushed inward through the wall
opposite, as scanner artefacts do. Used by the test cli.repair_scan_bunny; the output is
derived from the shared data and is written at test time, never committed.

    /usr/bin/python3 make_scan_with_self_intersections.py IN.obj OUT.obj [VERTICES]

Deterministic: the same input gives the same output."""
import sys

import numpy as np


def read_obj(path):
    points, faces = [], []
    for line in open(path):
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v":
            points.append([float(x) for x in parts[1:4]])
        elif parts[0] == "f":
            corners = [int(c.split("/")[0]) - 1 for c in parts[1:]]
            faces += [[corners[0], corners[k], corners[k + 1]] for k in range(1, len(corners) - 1)]
    return np.array(points), np.array(faces)


def ray_hits(origin, direction, tri, skip):
    """Distances along the ray to every triangle it hits (Moeller-Trumbore), skipping `skip`."""
    e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    h = np.cross(direction, e2)
    a = np.einsum("ij,ij->i", e1, h)
    ok = np.abs(a) > 1e-15
    f = np.where(ok, 1.0 / np.where(ok, a, 1), 0)
    s = origin - tri[:, 0]
    u = f * np.einsum("ij,ij->i", s, h)
    q = np.cross(s, e1)
    v = f * (q @ direction)
    t = f * np.einsum("ij,ij->i", e2, q)
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 1e-12)
    hit[skip] = False
    return t[hit]


def main():
    source, target = sys.argv[1], sys.argv[2]
    count = int(sys.argv[3]) if len(sys.argv) > 3 else 30
    points, faces = read_obj(source)
    tri = points[faces]
    face_normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals = np.zeros_like(points)
    for k in range(3):
        np.add.at(normals, faces[:, k], face_normals)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    if np.einsum("ij,ij->", tri[:, 0], face_normals) < 0:  # inward surface: flip normals
        normals = -normals
    diagonal = np.linalg.norm(points.max(0) - points.min(0))

    # The thinnest wall: inward rays from every 7th vertex, the nearest far side.
    best = None
    for i in range(0, len(points), 7):
        adjacent = np.any(faces == i, axis=1)
        hits = ray_hits(points[i], -normals[i], tri, adjacent)
        if len(hits) and hits.min() > 0.01 * diagonal and (best is None or hits.min() < best[1]):
            best = (i, hits.min())
    seed, thickness = best
    n0 = normals[seed]
    # The bump: the `count` vertices nearest the seed on its side of the wall.
    distance = np.linalg.norm(points - points[seed], axis=1)
    same_side = normals @ n0 > 0.5
    order = [i for i in np.argsort(distance) if same_side[i]][:count]
    radius = distance[order[-1]] * 1.0001
    bumped = points.copy()
    for i in order:
        weight = (1 - (distance[i] / radius) ** 2) ** 2
        bumped[i] -= n0 * (1.3 * thickness) * weight
    with open(target, "w") as out:
        out.write(f"# {source} with {count} vertices pushed through a wall of thickness {thickness:.6g}\n")
        for p in bumped:
            out.write("v %.9g %.9g %.9g\n" % tuple(p))
        for f in faces:
            out.write("f %d %d %d\n" % tuple(f + 1))
    print(f"make_scan: vertex {seed}, wall {thickness:.4g} ({thickness / diagonal:.3%} of the diagonal), "
          f"{count} vertices moved, bump radius {radius:.4g}")


main()
