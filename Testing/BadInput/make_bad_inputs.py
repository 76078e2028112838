"""Writes the corpus of bad surfaces (one defect each) into this folder.

    /usr/bin/python3 Testing/BadInput/make_bad_inputs.py Testing/BadInput

expected.tsv lists, per file, whether the CLI must fail or succeed with a warning, and the
text its message must contain."""
import math
import os
import re
import struct
import sys

out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))


def icosphere(levels=2):
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
         (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
         (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        cache, nf = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                p = [(v[a][k] + v[b][k]) / 2 for k in range(3)]
                n = math.sqrt(sum(x * x for x in p))
                v.append(tuple(x / n for x in p))
                cache[key] = len(v) - 1
            return cache[key]
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    return [list(p) for p in v], f


def write_obj(name, points, faces, extra=""):
    with open(os.path.join(out, name), "w") as obj:
        obj.write(f"# {extra}\n" if extra else "")
        for p in points:
            obj.write("v " + " ".join(repr(float(c)) if isinstance(c, float) else str(c) for c in p) + "\n")
        for face in faces:
            obj.write("f " + " ".join(str(i + 1) for i in face) + "\n")


def tetra(offset=(0, 0, 0), first=0):
    o = offset
    pts = [(o[0], o[1], o[2]), (o[0] + 1, o[1], o[2]), (o[0], o[1] + 1, o[2]), (o[0], o[1], o[2] + 1)]
    faces = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (2, 0, 3)]
    return pts, [tuple(i + first for i in f) for f in faces]


points, faces = icosphere()
expected = []

open(os.path.join(out, "empty.obj"), "w").close()
expected.append(("empty.obj", "fail", "is empty"))

# A VTK XML file (needs VTK's Python): its reader takes the NaN, the check of what was read refuses it.
from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkPolyData, vtkUnstructuredGrid  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter  # noqa: E402

poly, vtk_points, cells = vtkPolyData(), vtkPoints(), vtkCellArray()
for k, p in enumerate(points):
    vtk_points.InsertNextPoint(float("nan") if k == 5 else p[0], p[1], p[2])
for face in faces:
    cells.InsertNextCell(3, face)
poly.SetPoints(vtk_points)
poly.SetPolys(cells)
writer = vtkXMLPolyDataWriter()
writer.SetInputData(poly)
writer.SetFileName(os.path.join(out, "nan-coordinates.vtp"))
writer.SetDataModeToAscii()
writer.Write()
expected.append(("nan-coordinates.vtp", "fail", "NaN"))

write_obj("open.obj", points, faces[:-3])
expected.append(("open.obj", "fail", "open: "))

with open(os.path.join(out, "lines-only.obj"), "w") as obj:
    obj.write("v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2\nl 2 3\n")
expected.append(("lines-only.obj", "fail", "lines or vertices"))

# Every vertex written twice, the faces using either copy: the merge repairs it.
doubled = points + points
faces_doubled = [tuple(i + (len(points) if k % 2 else 0) for i in f) for k, f in enumerate(faces)]
write_obj("duplicate-vertices.obj", doubled, faces_doubled)
expected.append(("duplicate-vertices.obj", "ok", "coincident points merged"))

# A zero-area triangle: one vertex moved onto the midpoint of the opposite edge.
sliver = [list(p) for p in points]
a, b, c = faces[0]
sliver[c] = [(sliver[a][k] + sliver[b][k]) / 2 for k in range(3)]
write_obj("degenerate-triangle.obj", sliver, faces)
expected.append(("degenerate-triangle.obj", "fail", "degenerate"))

# A fin: one extra triangle on an existing edge.
a, b, _ = faces[0]
fin_points = points + [[0.0, 0.0, 2.0]]
write_obj("nonmanifold-edge.obj", fin_points, faces + [(a, b, len(points))])
expected.append(("nonmanifold-edge.obj", "fail", "more than two triangles"))

# Two tetrahedra touching at one vertex.
p1, f1 = tetra()
p2 = [(-1, -1, 0), (0, 0, 0), (-1, 0, -1), (0, -1, -1)]  # a second tet whose corner is (0, 0, 0)
write_obj("nonmanifold-vertex.obj", p1 + p2, f1 + [(4, 6, 5), (4, 5, 7), (5, 6, 7), (6, 4, 7)])
expected.append(("nonmanifold-vertex.obj", "fail", "non-manifold at"))

p2, f2 = tetra((5, 0, 0), first=4)
write_obj("two-components.obj", p1 + p2, f1 + f2)
expected.append(("two-components.obj", "fail", "2 connected components"))

# A torus: genus 1.
ring, tube = 24, 12
torus_points, torus_faces = [], []
for i in range(ring):
    for j in range(tube):
        u, w = 2 * math.pi * i / ring, 2 * math.pi * j / tube
        torus_points.append([(1 + 0.35 * math.cos(w)) * math.cos(u), (1 + 0.35 * math.cos(w)) * math.sin(u),
                             0.35 * math.sin(w)])
for i in range(ring):
    for j in range(tube):
        a, b = i * tube + j, ((i + 1) % ring) * tube + j
        c, d = ((i + 1) % ring) * tube + (j + 1) % tube, i * tube + (j + 1) % tube
        torus_faces += [(a, b, c), (a, c, d)]
write_obj("torus.obj", torus_points, torus_faces)
expected.append(("torus.obj", "fail", "genus 1"))

write_obj("inward.obj", points, [(a, c, b) for a, b, c in faces])
expected.append(("inward.obj", "ok", "turned outward"))

mixed = [(a, c, b) if k % 7 == 0 else (a, b, c) for k, (a, b, c) in enumerate(faces)]
write_obj("inconsistent-orientation.obj", points, mixed)
expected.append(("inconsistent-orientation.obj", "ok", "flipped to agree"))

pushed = [list(p) for p in points]
pushed[0] = [-1.3 * x for x in pushed[0]]
write_obj("self-intersecting.obj", pushed, faces)
expected.append(("self-intersecting.obj", "fail", "intersects itself"))

# Quads: a cube of 6 polygons, triangulated on reading.
cube = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
write_obj("quads.obj", cube, quads)
expected.append(("quads.obj", "ok", ""))

with open(os.path.join(out, "garbage.stl"), "w") as stl:
    stl.write("this is not a mesh\n")
expected.append(("garbage.stl", "fail", "no mesh"))

# Numbers the readers would take silently, in every format the CLI reads: each file is the
# icosphere with one defect, refused with the file, the line (text) or element (binary)
# and the defect. The OBJ files have a comment on line 1: vertex k is on line k + 2.


def with_token(k, axis, token):
    edited = [list(p) for p in points]
    edited[k][axis] = token
    return edited


write_obj("nan-coordinate.obj", with_token(0, 2, "nan"), faces, "vertex 1 has z = nan")
expected.append(("nan-coordinate.obj", "fail", "OBJ line 2: the vertex's z coordinate 'nan' is not a finite number"))
write_obj("inf-coordinate.obj", with_token(0, 1, "-inf"), faces, "vertex 1 has y = -inf")
expected.append(("inf-coordinate.obj", "fail", "OBJ line 2: the vertex's y coordinate '-inf' is not a finite number"))
write_obj("overflow-coordinate.obj", with_token(3, 0, "1e999"), faces, "vertex 4 has x = 1e999")
expected.append(("overflow-coordinate.obj", "fail", "OBJ line 5: the vertex's x coordinate '1e999' overflows a double"))
write_obj("garbage-coordinate.obj", with_token(3, 0, "0.5.5"), faces, "vertex 4 has x = 0.5.5")
expected.append(("garbage-coordinate.obj", "fail", "OBJ line 5: the vertex's x coordinate '0.5.5' is not a number"))
first_face = 2 + len(points)
write_obj("zero-index.obj", points, [(-1, 1, 2)] + faces[1:], "face 1 has the index 0")
expected.append(("zero-index.obj", "fail", f"OBJ line {first_face}: face corner '0': OBJ vertex indices start at 1"))
write_obj("out-of-range-index.obj", points, faces[:5] + [(0, 1, len(points))] + faces[6:],
          "face 6 refers to vertex 163 of 162")
expected.append(("out-of-range-index.obj", "fail",
                 f"OBJ line {first_face + 5}: face corner '163' is out of range: the file has 162 vertices"))
write_obj("two-corner-face.obj", points, faces[:5] + [faces[5][:2]] + faces[6:], "face 6 has two corners")
expected.append(("two-corner-face.obj", "fail", f"OBJ line {first_face + 5}: a face needs at least three corners"))


def normal(face, pts):
    a, b, c = (pts[i] for i in face)
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / length for x in n]


def write_ascii_stl(name, token=None, drop_third_vertex_of=None):
    """ASCII STL: line 1 "solid", then 7 lines per facet; facet f's corner c is on line
    4 + 7 f + c. token = (facet, corner, axis, text) replaces one coordinate."""
    lines = ["solid icosphere"]
    for f, face in enumerate(faces):
        lines += ["  facet normal %r %r %r" % tuple(normal(face, points)), "    outer loop"]
        for c, i in enumerate(face):
            if f == drop_third_vertex_of and c == 2:
                continue
            xyz = [repr(float(x)) for x in points[i]]
            if token and token[0] == f and token[1] == c:
                xyz[token[2]] = token[3]
            lines.append("      vertex " + " ".join(xyz))
        lines += ["    endloop", "  endfacet"]
    lines.append("endsolid icosphere")
    with open(os.path.join(out, name), "w") as stl:
        stl.write("\n".join(lines) + "\n")


def write_binary_stl(name, value=None, cut=0):
    """Binary STL (its header starts with "solid": the size tells it from ASCII); value =
    (triangle, corner, axis, float) replaces one coordinate; cut drops bytes at the end."""
    data = bytearray(b"solid binary icosphere".ljust(80, b" "))
    data += struct.pack("<I", len(faces))
    for f, face in enumerate(faces):
        data += struct.pack("<3f", *normal(face, points))
        for c, i in enumerate(face):
            xyz = list(points[i])
            if value and value[0] == f and value[1] == c:
                xyz[value[2]] = value[3]
            data += struct.pack("<3f", *xyz)
        data += b"\0\0"
    with open(os.path.join(out, name), "wb") as stl:
        stl.write(bytes(data[:len(data) - cut]))


write_ascii_stl("sphere-ascii.stl")
expected.append(("sphere-ascii.stl", "ok", ""))
write_binary_stl("sphere-binary.stl")
expected.append(("sphere-binary.stl", "ok", ""))
write_ascii_stl("nan-coordinate-ascii.stl", (0, 0, 0, "nan"))
expected.append(("nan-coordinate-ascii.stl", "fail", "STL line 4: the vertex's x coordinate 'nan' is not a finite number"))
write_ascii_stl("inf-coordinate-ascii.stl", (2, 1, 2, "inf"))
expected.append(("inf-coordinate-ascii.stl", "fail", "STL line 19: the vertex's z coordinate 'inf' is not a finite number"))
write_ascii_stl("overflow-coordinate-ascii.stl", (0, 0, 1, "1e39"))
expected.append(("overflow-coordinate-ascii.stl", "fail", "STL line 4: the vertex's y coordinate '1e39' overflows a float"))
write_ascii_stl("garbage-coordinate-ascii.stl", (0, 0, 0, "zero"))
expected.append(("garbage-coordinate-ascii.stl", "fail", "STL line 4: the vertex's x coordinate 'zero' is not a number"))
write_ascii_stl("two-vertex-facet-ascii.stl", drop_third_vertex_of=0)
expected.append(("two-vertex-facet-ascii.stl", "fail", "STL line 6: a facet has 2 vertices (three needed)"))
write_binary_stl("nan-coordinate-binary.stl", (5, 1, 1, float("nan")))
expected.append(("nan-coordinate-binary.stl", "fail",
                 "binary STL triangle 5 (counted from 0), corner 2: the y coordinate is nan"))
write_binary_stl("inf-coordinate-binary.stl", (5, 1, 1, float("inf")))
expected.append(("inf-coordinate-binary.stl", "fail", "corner 2: the y coordinate is inf"))
write_binary_stl("truncated-binary.stl", cut=30)
expected.append(("truncated-binary.stl", "fail", "the header announces 320 triangles but the file holds 319"))


def write_ply(name, binary=False, vertex=None, face=None, cut=0):
    """PLY of the icosphere: 10 header lines, vertex k on line 11 + k, face j on line
    173 + j (ASCII). vertex = (k, axis, text or float); face = (j, list of corners)."""
    header = ["ply", "format " + ("binary_little_endian" if binary else "ascii") + " 1.0", "comment icosphere",
              f"element vertex {len(points)}", "property float x", "property float y", "property float z",
              f"element face {len(faces)}", "property list uchar int vertex_indices", "end_header"]
    body = bytearray()
    lines = []
    for k, p in enumerate(points):
        xyz = list(p)
        if vertex and vertex[0] == k:
            xyz[vertex[1]] = vertex[2]
        if binary:
            body += struct.pack("<3f", *xyz)
        else:
            lines.append(" ".join(x if isinstance(x, str) else repr(float(x)) for x in xyz))
    for j, f in enumerate(faces):
        corners = face[1] if face and face[0] == j else list(f)
        if binary:
            body += struct.pack("<B", len(corners)) + struct.pack(f"<{len(corners)}i", *corners)
        else:
            lines.append(" ".join(str(x) for x in [len(corners)] + corners))
    data = ("\n".join(header) + "\n").encode() + (bytes(body) if binary else ("\n".join(lines) + "\n").encode())
    with open(os.path.join(out, name), "wb") as ply:
        ply.write(data[:len(data) - cut])


write_ply("sphere-ascii.ply")
expected.append(("sphere-ascii.ply", "ok", ""))
write_ply("sphere-binary.ply", binary=True)
expected.append(("sphere-binary.ply", "ok", ""))
write_ply("nan-coordinate-ascii.ply", vertex=(3, 0, "nan"))
expected.append(("nan-coordinate-ascii.ply", "fail", "PLY line 14: vertex 3 (counted from 0): x 'nan' is not a finite number"))
write_ply("inf-coordinate-ascii.ply", vertex=(3, 2, "inf"))
expected.append(("inf-coordinate-ascii.ply", "fail", "PLY line 14: vertex 3 (counted from 0): z 'inf' is not a finite number"))
write_ply("overflow-coordinate-ascii.ply", vertex=(3, 1, "-1e999"))
expected.append(("overflow-coordinate-ascii.ply", "fail", "PLY line 14: vertex 3 (counted from 0): y '-1e999' overflows a double"))
# vtkPLYReader reads this vertex as x = 0 without a word.
write_ply("garbage-coordinate-ascii.ply", vertex=(3, 0, "abc"))
expected.append(("garbage-coordinate-ascii.ply", "fail", "PLY line 14: vertex 3 (counted from 0): x 'abc' is not a number"))
write_ply("out-of-range-index-ascii.ply", face=(7, [0, 1, len(points)]))
expected.append(("out-of-range-index-ascii.ply", "fail",
                 "PLY line 180: face 7 (counted from 0): corner index 162 is out of range: the file declares 162 vertices"))
write_ply("negative-index-ascii.ply", face=(7, [0, 1, -1]))
expected.append(("negative-index-ascii.ply", "fail", "PLY line 180: face 7 (counted from 0): corner index -1 is out of range"))
write_ply("two-corner-face-ascii.ply", face=(7, [0, 1]))
expected.append(("two-corner-face-ascii.ply", "fail", "PLY line 180: face 7 (counted from 0): it has 2 corners (three needed)"))
write_ply("nan-coordinate-binary.ply", binary=True, vertex=(3, 0, float("nan")))
expected.append(("nan-coordinate-binary.ply", "fail", "binary PLY vertex 3 (counted from 0): its x coordinate is nan"))
# vtkPLYReader takes this index and the CLI crashed on it.
write_ply("out-of-range-index-binary.ply", binary=True, face=(7, [0, 1, 99999]))
expected.append(("out-of-range-index-binary.ply", "fail",
                 "binary PLY face 7 (counted from 0): corner index 99999 is out of range"))
write_ply("two-corner-face-binary.ply", binary=True, face=(7, [0, 1]))
expected.append(("two-corner-face-binary.ply", "fail", "binary PLY face 7 (counted from 0): it has 2 corners"))
write_ply("truncated-binary.ply", binary=True, cut=7)
expected.append(("truncated-binary.ply", "fail", "binary PLY face 319 (counted from 0): the file ends inside it"))


def write_legacy_vtk(name, point=None, polygon=None):
    """Legacy ASCII VTK: 5 header lines, point k on line 6 + k, then POLYGONS."""
    lines = ["# vtk DataFile Version 4.2", "icosphere", "ASCII", "DATASET POLYDATA", f"POINTS {len(points)} double"]
    for k, p in enumerate(points):
        xyz = [repr(float(x)) for x in p]
        if point and point[0] == k:
            xyz[point[1]] = point[2]
        lines.append(" ".join(xyz))
    lines.append(f"POLYGONS {len(faces)} {4 * len(faces)}")
    for j, f in enumerate(faces):
        corners = polygon[1] if polygon and polygon[0] == j else list(f)
        lines.append(" ".join(str(x) for x in [len(corners)] + corners))
    with open(os.path.join(out, name), "w") as vtk:
        vtk.write("\n".join(lines) + "\n")


write_legacy_vtk("sphere.vtk")
expected.append(("sphere.vtk", "ok", ""))
write_legacy_vtk("nan-coordinate.vtk", point=(3, 1, "nan"))
expected.append(("nan-coordinate.vtk", "fail", "VTK line 9: point 3 (counted from 0): its y coordinate 'nan' is not a finite number"))
write_legacy_vtk("overflow-coordinate.vtk", point=(3, 2, "1e999"))
expected.append(("overflow-coordinate.vtk", "fail", "VTK line 9: point 3 (counted from 0): its z coordinate '1e999' overflows a double"))
write_legacy_vtk("garbage-coordinate.vtk", point=(3, 0, "x"))
expected.append(("garbage-coordinate.vtk", "fail", "VTK line 9: point 3 (counted from 0): its x coordinate 'x' is not a number"))
write_legacy_vtk("out-of-range-index.vtk", polygon=(7, [0, 1, 500]))
expected.append(("out-of-range-index.vtk", "fail", "cell 7 refers to point 500, not one of the 162 points"))


def write_xml(name, grid, vtu=False, base64=False):
    writer = vtkXMLUnstructuredGridWriter() if vtu else vtkXMLPolyDataWriter()
    writer.SetInputData(grid)
    writer.SetFileName(os.path.join(out, name))
    if base64:
        writer.SetDataModeToBinary()
        writer.SetCompressorTypeToNone()
    else:
        writer.SetDataModeToAscii()
    writer.Write()


def icosphere_polydata(point=None, polygon=None):
    poly, vtk_points, cells = vtkPolyData(), vtkPoints(), vtkCellArray()
    for k, p in enumerate(points):
        xyz = list(p)
        if point and point[0] == k:
            xyz[point[1]] = point[2]
        vtk_points.InsertNextPoint(*xyz)
    for j, face in enumerate(faces):
        corners = polygon[1] if polygon and polygon[0] == j else face
        cells.InsertNextCell(len(corners), corners)
    poly.SetPoints(vtk_points)
    poly.SetPolys(cells)
    return poly


def icosphere_tets(point=None, tet=None):
    """The icosphere filled by a fan of tets from its centre (point 162)."""
    grid, vtk_points = vtkUnstructuredGrid(), vtkPoints()
    for k, p in enumerate(points + [[0.0, 0.0, 0.0]]):
        xyz = list(p)
        if point and point[0] == k:
            xyz[point[1]] = point[2]
        vtk_points.InsertNextPoint(*xyz)
    grid.SetPoints(vtk_points)
    for j, (a, b, c) in enumerate(faces):
        corners = tet[1] if tet and tet[0] == j else [a, b, c, len(points)]
        grid.InsertNextCell(VTK_TETRA, 4, corners)
    return grid


# Base64: the XML reader fails on "inf" as ASCII text, and takes it in binary data. VTK's
# writer adds the array's norm range as an InformationKey, "inf" included, which its
# reader fails on too: other writers do not add it.
write_xml("inf-coordinates.vtp", icosphere_polydata(point=(5, 1, float("inf"))), base64=True)
with open(os.path.join(out, "inf-coordinates.vtp")) as xml:
    text = xml.read()
with open(os.path.join(out, "inf-coordinates.vtp"), "w") as xml:
    xml.write(re.sub(r"\s*<InformationKey[^>]*>.*?</InformationKey>", "", text, flags=re.S))
expected.append(("inf-coordinates.vtp", "fail", "point 5 has a NaN or infinite coordinate (y = inf)"))
write_xml("out-of-range-index.vtp", icosphere_polydata(polygon=(7, [0, 1, 500])))
expected.append(("out-of-range-index.vtp", "fail", "cell 7 refers to point 500, not one of the 162 points"))
write_xml("two-point-polygon.vtp", icosphere_polydata(polygon=(7, [0, 1])))
expected.append(("two-point-polygon.vtp", "fail", "cell 7 is a polygon of 2 points (at least 3 needed)"))
write_xml("sphere-tets.vtu", icosphere_tets(), vtu=True)
expected.append(("sphere-tets.vtu", "ok", ""))
write_xml("nan-coordinates.vtu", icosphere_tets(point=(162, 0, float("nan"))), vtu=True)
expected.append(("nan-coordinates.vtu", "fail", "point 162 has a NaN or infinite coordinate (x = nan)"))
write_xml("out-of-range-index.vtu", icosphere_tets(tet=(7, [0, 1, 2, 500])), vtu=True)
expected.append(("out-of-range-index.vtu", "fail", "cell 7 refers to point 500, not one of the 163 points"))

with open(os.path.join(out, "expected.tsv"), "w") as table:
    table.write("# file\toutcome\tmessage contains\n")
    for row in expected:
        table.write("\t".join(row) + "\n")
print(f"make_bad_inputs: {len(expected)} files in {out}")
