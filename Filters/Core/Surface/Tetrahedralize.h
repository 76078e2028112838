// Step 1: a quality tetrahedral mesh of a closed surface, by TetGen (the library).
#pragma once

#include "MemoryEstimate.h"
#include "Mesh.h"
#include "Status.h"

#include <string>
#include <vector>

namespace ht
{
struct TetrahedralizeOptions
{
  // Wanted vertex count (0: none). The volume bound is derived from the shape's volume
  // (see Tetrahedralize.cxx); the count reached is reported, not guaranteed.
  int targetVertices = 0;
  double maxVolume = 0;         // explicit max tet volume (0: none); overrides targetVertices
  double radiusEdgeRatio = 1.2; // TetGen -q bound; 0 disables quality refinement
  double minDihedralDegrees = 0; // TetGen -q/<angle> bound (0: TetGen's default)
  bool preserveSurface = true;   // TetGen -Y: no Steiner points on the boundary
  std::string extraSwitches;     // appended verbatim (advanced)
  // Seconds one TetGen run may take (0: no limit). On timeout the call fails; TetGen cannot
  // be interrupted, so its thread runs on in the background until it ends.
  double timeLimitSeconds = 0;
  // Refuse, before TetGen runs, a size whose estimated peak memory exceeds the memory
  // available (MemoryEstimate.h). The size is the target, or for a volume bound the count
  // it implies (N0 + k Vol / a, with N0 taken as the surface's vertex count).
  bool checkMemory = true;
  MapKind memoryEstimateFor = MapKind::Harmonic; // the map the estimate is for
};

struct TetrahedralizeResult
{
  TetMesh mesh; // positively oriented tets
  // #V: index of the input surface point each output vertex coincides with, -1 for
  // Steiner points (interior, or on the boundary when the surface is not preserved).
  std::vector<int> surfacePointOfVertex;
  std::string switches;      // the TetGen switches used
  double volumeBound = 0;    // the -a bound used (0: none)
  double surfaceVolume = 0;  // signed volume enclosed by the input surface
  int runs = 0;              // TetGen runs (up to three to reach a target)
  int verticesWithoutBound = 0;   // N0: the count TetGen reaches with no volume bound
  double volumeBoundConstant = 0; // k = (N - N0) bound / volume of the run kept
  std::string note;          // a remark for the user, e.g. a target below what the surface allows
};

// Fails with TetGen's reason (self-intersection, input error, ...) as a message, and with
// the estimate when the mesh asked for would not fit in memory (checkMemory); TetGen's
// int exceptions and a failed allocation (std::bad_alloc) never leave this function.
Status tetrahedralize(const SurfaceMesh& surface, const TetrahedralizeOptions& options,
  TetrahedralizeResult& result);

// Signed volume enclosed by a closed triangle surface (positive when outward oriented).
double enclosedVolume(const SurfaceMesh& surface);
}
