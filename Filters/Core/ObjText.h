// A small reader of Wavefront OBJ text into a SurfaceMesh, without VTK: used by the fuzz
// target (Testing/Fuzz) and by anything in the core that needs a mesh from text.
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
// or "i/t/n"; indices are 1-based, negative ones count back from the last vertex read
// so far. Faces with more than three corners are fan-triangulated. Fails with the line
// number on a malformed number, a face with fewer than three corners, or an index out of
// range. Comments (#) and other statements are skipped. Never throws.
Status parseObjText(const std::string& text, SurfaceMesh& mesh, ObjTextReport& report);
}
