// A small reader of Wavefront OBJ text into a SurfaceMesh, without VTK: the check the CLI
// runs on an OBJ file before vtkOBJReader reads it, the fuzz target's reader
// (Testing/Fuzz), and anything in the core that needs a mesh from text.
#pragma once

#include "Mesh.h"
#include "Status.h"

#include <string>

namespace ht
{
struct ObjTextReport
{
  long long vertexLines = 0;   // "v" lines read
  long long faceLines = 0;     // "f" lines read
  long long polygons = 0;      // faces with more than three corners (fan-triangulated)
  long long lineElements = 0;  // "l" lines (ignored: no triangles)
  long long pointElements = 0; // "p" lines (ignored)
  long long ignoredLines = 0;  // any other statement (vt, vn, g, usemtl, ...)
};

// Reads "v x y z [w]" and "f i j k ..." statements. Face corners may be "i", "i/t", "i//n"
// or "i/t/n"; indices are 1-based and may refer to vertices further down the file,
// negative ones count back from the last vertex read so far. Faces with more than three
// corners are fan-triangulated. Comments (#) and other statements are skipped. Fails with
// "OBJ line N: " and the defect on a coordinate that is not a number, not finite (nan,
// inf) or overflows (1e999), a vertex with fewer than three coordinates, a face corner
// that is no index, 0 or out of range, and a face with fewer than three corners: the
// cases vtkOBJReader reads silently as 0 or as another mesh. Never throws.
Status parseObjText(const std::string& text, SurfaceMesh& mesh, ObjTextReport& report);
}
