// What decides whether a triangle surface bounds a solid the method can map: its topology
// (boundary and non-manifold edges, components, Euler characteristic) and whether its
// coordinates are finite. prepareSurface (SurfacePreparation.h) turns them into the checks,
// each failing with one line.
#pragma once

#include "Mesh.h"
#include "Status.h"

namespace ht
{
struct SurfaceTopology
{
  int vertices = 0;          // referenced vertices
  int triangles = 0;
  int edges = 0;
  int boundaryEdges = 0;     // edges with one triangle
  int nonManifoldEdges = 0;  // edges with three or more triangles
  int components = 0;        // edge-connected components of triangles
  int degenerateTriangles = 0;
  int eulerCharacteristic = 0; // V - E + F, 2 for a closed genus-0 surface
  double signedVolume = 0;
};

SurfaceTopology measureSurfaceTopology(const SurfaceMesh& surface);

// Fails when a point has a NaN or infinite coordinate, naming the first one and how many:
// "point 5 has a NaN or infinite coordinate (x = nan)" or "3 points have NaN or infinite
// coordinates, the first point 5 (x = nan)". The one check of finite coordinates: the
// CLI's readers, prepareSurface and tetrahedralize all call it.
Status checkFiniteCoordinates(const Points& points);
}
