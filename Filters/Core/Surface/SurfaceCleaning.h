// Exact clean-up of a triangle surface before meshing: coincident points merged,
// unreferenced points dropped, triangles with a repeated vertex dropped.
#pragma once

#include "Mesh.h"

#include <string>
#include <vector>

namespace ht
{
struct SurfaceCleaning
{
  std::vector<int> originalOfPoint;    // #V of the cleaned surface: index in the input
  std::vector<int> originalOfTriangle; // #F of the cleaned surface: index in the input
  int mergedPoints = 0;             // input points equal to an earlier one
  int unreferencedPoints = 0;       // input points no triangle uses
  int collapsedTriangles = 0;       // triangles with a repeated vertex after merging
  // A one-line summary of what was changed, empty when nothing was.
  std::string summary() const;
};

// Points are merged only when their coordinates are bitwise equal (what readers that
// split vertices by texture coordinate, such as VTK's OBJ reader, produce); nearly
// coincident points are left for the self-intersection checks.
SurfaceMesh cleanSurface(const SurfaceMesh& surface, SurfaceCleaning& report);
}
