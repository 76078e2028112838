# What the bijectivity repair left, tet by tet: run on the output of
#   harmonic-transfer parameterize --input SURFACE --output DIR
# as
#   /usr/bin/python3 scripts/residue_report.py DIR
# For every tet still not positive in DIR/cuboid.vtu (the parameter space) it prints its
# vertices with their PatchMask, its det J (parameter volume / source volume) and where it
# lies; then, for each of its vertices, the largest smallest det J its star can reach by
# moving that vertex alone (a linear program in the vertex's free coordinates, rescaled so
# that the solver's tolerances do not hide a det J of 1e-9: a value <= 0 means no single
# move clears the star); then the twist check of docs/decisions.md section 17: around
# every cuboid edge line, the angular orders that the tets with two vertices on the line
# impose, and the cycles among them (a cycle: no positions exist, only flips help).
# Needs ParaView's VTK (python3-paraview) and SciPy (python3-scipy).
import sys
from collections import defaultdict

import numpy as np
from scipy.optimize import linprog
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader


def load(path):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid.GetNumberOfCells() == 0:
        sys.exit(f"residue_report: {path} has no cells")
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    tets = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    return grid, points, tets


def volumes(points, tets):
    a, b, c, d = (points[tets[:, i]] for i in range(4))
    return np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6


def free_axes(mask):
    # patch p fixes coordinate p // 2 (PatchMask bit p)
    return [not any((mask >> p) & 1 and p // 2 == k for p in range(6)) for k in range(3)]


# Even permutations of (0 1 2 3) that bring position k last.
LAST = {0: [1, 3, 2, 0], 1: [0, 2, 3, 1], 2: [0, 3, 1, 2], 3: [0, 1, 2, 3]}


def best_single_move(v, P, T, source_volume, incident, mask, box):
    """The largest smallest det J over the star of v, moving v alone; and the move."""
    free = free_axes(mask[v])
    rows, offsets = [], []
    for t in incident[v]:
        tet = list(T[t])
        q = [tet[i] for i in LAST[tet.index(v)]]
        n = np.cross(P[q[1]] - P[q[0]], P[q[2]] - P[q[0]]) / 6 / source_volume[t]
        rows.append(n)
        offsets.append(n.dot(P[v] - P[q[0]]))  # det J(x_v + delta) = offset + n . delta
    A, b = np.array(rows), np.array(offsets)
    scale = np.median(np.abs(b)) + 1e-300
    reach = max(np.linalg.norm(P[T[t]] - P[v], axis=1).max() for t in incident[v])
    # unknowns: delta / reach (3), s;  (b + reach A . d) / scale >= s
    bounds = [((-P[v, k]) / reach, (box[k] - P[v, k]) / reach) if free[k] else (0, 0)
              for k in range(3)] + [(None, 1e3)]
    lp = linprog(np.r_[0, 0, 0, -1.0], A_ub=np.c_[-reach * A / scale, np.ones(len(A))],
                 b_ub=b / scale, bounds=bounds, method="highs")
    if not lp.success:
        return float("nan"), b.min()
    return -lp.fun * scale, b.min()


def twist_cycles(P, T, mask):
    """Per cuboid edge line: the order constraints on the angle about the line, and cycles."""
    lines = [(p, q) for p in range(6) for q in range(p + 1, 6) if p // 2 != q // 2]
    box = P.max(axis=0)
    found = {}
    for p, q in lines:
        k = 3 - p // 2 - q // 2  # the line's own axis
        graph = defaultdict(set)
        for tet in T:
            on = [v for v in tet if (mask[v] >> p) & 1 and (mask[v] >> q) & 1]
            if len(on) != 2:
                continue
            a, b = on
            c, d = [v for v in tet if v not in on]
            order = [list(tet).index(v) for v in (a, b, c, d)]
            inversions = sum(order[i] > order[j] for i in range(4) for j in range(i + 1, 4))
            sign = (1 if inversions % 2 == 0 else -1) * (1 if P[b, k] > P[a, k] else -1)
            name = lambda v: f"face{p}" if (mask[v] >> p) & 1 else f"face{q}" if (mask[v] >> q) & 1 else int(v)
            low, high = (name(c), name(d)) if sign > 0 else (name(d), name(c))
            graph[low].add(high)  # the angle of high must exceed the angle of low
        if not graph:
            continue
        # the two faces bound the wedge: every interior vertex lies between them
        line = {pp // 2: (box[pp // 2] if pp % 2 == 0 else 0.0) for pp in (p, q)}
        i, j = (k + 1) % 3, (k + 2) % 3
        def face_angle(patch):
            direction = np.zeros(3)
            other = i if patch // 2 == j else j
            direction[other] = -1.0 if line[other] > 0 else 1.0
            return np.arctan2(direction[j], direction[i])
        ap, aq = face_angle(p), face_angle(q)
        # the wedge is the quarter turn from one face to the other, counterclockwise
        low, high = (f"face{p}", f"face{q}") if (aq - ap) % (2 * np.pi) < np.pi else (f"face{q}", f"face{p}")
        interior = {v for v in list(graph) + [w for s in graph.values() for w in s] if not isinstance(v, str)}
        for v in interior:
            graph[low].add(v)
            graph[v].add(high)
        found[(p, q)] = [c for c in strongly_connected(graph) if len(c) > 1]
    return found


def strongly_connected(graph):
    index, low, stack, on_stack, out = {}, {}, [], set(), []
    counter = [0]
    def visit(root):  # Tarjan, iterative
        work = [(root, iter(graph.get(root, ())))]
        index[root] = low[root] = counter[0]; counter[0] += 1
        stack.append(root); on_stack.add(root)
        while work:
            v, children = work[-1]
            advanced = False
            for w in children:
                if w not in index:
                    index[w] = low[w] = counter[0]; counter[0] += 1
                    stack.append(w); on_stack.add(w)
                    work.append((w, iter(graph.get(w, ()))))
                    advanced = True
                    break
                if w in on_stack:
                    low[v] = min(low[v], index[w])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                component = []
                while True:
                    w = stack.pop(); on_stack.discard(w); component.append(w)
                    if w == v:
                        break
                out.append(component)
    for v in list(graph):
        if v not in index:
            visit(v)
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: residue_report.py DIR (the output folder of harmonic-transfer parameterize)")
    folder = sys.argv[1]
    _, X, T = load(folder + "/volume.vtu")
    grid, P, T2 = load(folder + "/cuboid.vtu")
    if T.shape != T2.shape or (T != T2).any():
        sys.exit("residue_report: volume.vtu and cuboid.vtu have different cells")
    mask_array = grid.GetPointData().GetArray("PatchMask")
    if mask_array is None:
        sys.exit("residue_report: cuboid.vtu has no PatchMask array")
    mask = vtk_to_numpy(mask_array).astype(int)
    source_volume, parameter_volume = volumes(X, T), volumes(P, T)
    bad = np.where(parameter_volume <= 0)[0]
    print(f"{len(T)} tets, {len(bad)} not positive in parameter space "
          f"(plain floating point; the pipeline's count uses an exact predicate)")
    incident = defaultdict(list)
    for t in bad:
        for v in T[t]:
            incident[v] = []
    for t, tet in enumerate(T):
        for v in tet:
            if v in incident:
                incident[v].append(t)
    box = P.max(axis=0)
    for t in bad[:50]:
        q = P[T[t]]
        edges = [np.linalg.norm(q[a] - q[b]) for a in range(4) for b in range(a + 1, 4)]
        print(f"tet {t}: vertices {list(T[t])} masks {list(mask[T[t]])} det J "
              f"{parameter_volume[t] / source_volume[t]:.3g}, edges {min(edges):.2g}..{max(edges):.2g}, "
              f"at {np.round(q.mean(axis=0), 6)}")
        for v in T[t]:
            best, now = best_single_move(v, P, T, source_volume, incident, mask, box)
            print(f"    vertex {v} (mask {mask[v]}, {len(incident[v])} tets): smallest det J now "
                  f"{now:.3g}, best by moving it alone {best:.3g}")
    cycles = twist_cycles(P, T, mask)
    total = sum(len(c) for c in cycles.values())
    for line, found in cycles.items():
        if found:
            print(f"edge line between patches {line}: cycles {[sorted(map(str, c)) for c in found][:5]}")
    print(f"twist cycles: {total}")


if __name__ == "__main__":
    main()
