// Everything done to a user's surface before it is meshed: exact clean-up, the checks that
// it bounds a solid the method can map, and the repairs a user may ask for. Each problem
// comes back as one line naming it; each change made is reported.
#pragma once

#include "SelfIntersections.h"
#include "Status.h"
#include "SurfaceChecks.h"
#include "SurfaceCleaning.h"

#include <string>
#include <vector>

namespace ht
{
struct SurfacePreparationOptions
{
  bool keepLargestComponent = false;    // drop every component but the largest (by area)
  bool checkSelfIntersections = true;   // refuse crossing triangles (TetGen would fail)
  bool repairSelfIntersections = false; // remove them (CGAL) instead, and go on
  // Edges shorter than this fraction of the mean edge length are collapsed to their
  // midpoints where that keeps the surface a closed manifold and turns no triangle over
  // (collapseShortEdges; 0: none). Isosurfaces of segmentations have them (a vertex of
  // marching cubes next to a grid point), and TetGen, which keeps the surface's
  // triangles, makes tets from them that are slivers before any map.
  double shortEdgeFraction = 1e-2;
};

struct SurfacePreparationReport
{
  SurfaceCleaning cleaning;      // merges and drops, with originalOfPoint/OfTriangle
  SurfaceTopology topology;      // of the surface handed on
  int nonManifoldVertices = 0;   // vertices whose triangles do not form one fan
  int droppedComponents = 0;     // with keepLargestComponent
  int reorientedTriangles = 0;   // flipped to agree with their neighbours
  int shortEdgesCollapsed = 0;   // with shortEdgeFraction
  bool reversed = false;         // the whole surface was inward and was turned outward
  long long selfIntersectionsFound = 0;
  long long selfIntersectionsLeft = 0;
  double repairHausdorff = 0;    // distance between input and repaired surface (repair only)
  std::vector<std::string> changes; // one line per change made, for warnings
};

// On success `surface` is closed, edge- and vertex-manifold, one component, genus 0,
// consistently and outward oriented, with no crossing triangles (unless the check is
// off). report.cleaning.originalOfPoint/originalOfTriangle map it back to the input.
Status prepareSurface(SurfaceMesh& surface, const SurfacePreparationOptions& options,
  SurfacePreparationReport& report);

// Collapses every edge shorter than fraction times the mean edge length to its midpoint,
// shortest first, where the link condition holds (the two end points share exactly the two
// vertices opposite the edge: the surface stays a closed 2-manifold of the same genus) and
// no triangle around the new point turns over or becomes degenerate; repeated until no
// such edge is left. A surface of 4 points is left alone. originalOfPoint and
// originalOfTriangle (#V and #F of surface, or empty for the identity) are carried over:
// the point kept by a collapse keeps its origin. Returns the number of collapses.
int collapseShortEdges(SurfaceMesh& surface, double fraction, std::vector<int>& originalOfPoint,
  std::vector<int>& originalOfTriangle);

// Vertices whose incident triangles form more than one fan (two cones meeting at a tip).
int countNonManifoldVertices(const SurfaceMesh& surface);

// Removes crossing triangles, keeping the genus (CGAL's
// Polygon_mesh_processing::experimental::remove_self_intersections). Fails when CGAL is
// not built in or when the repair leaves crossings. Defined in SelfIntersectionRepair.cxx.
Status repairSelfIntersections(SurfaceMesh& surface, double& hausdorff);
}
