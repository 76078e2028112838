// The parameterization pipeline of the CLI: the same VTK filters the plugin exposes,
// run in order, with their errors collected as one-line messages.
#pragma once

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class ProgressLine;
class vtkPointSet;
class vtkPolyData;
class vtkUnstructuredGrid;

struct ParameterizeOptions
{
  long long targetVertices = 0;
  double maxVolume = 0;
  double radiusEdgeRatio = 1.2;
  double minDihedralAngle = 0;          // TetGen's dihedral bound in degrees (0: none)
  bool preserveSurface = true;
  bool keepLargestComponent = false;
  bool checkSelfIntersections = true;
  bool repairSelfIntersections = false;
  double shortEdgeFraction = 0.01;      // edges below it (of the mean) collapsed, 0: none
  double tetgenTimeLimit = 0;           // seconds, 0: none
  double optimizeTimeLimit = 0;         // seconds of the map optimization, 0: none
  int newtonSolver = 0;                 // vtkHTCuboidMap::NewtonSolvers
  bool ignoreMemoryEstimate = false;    // mesh a size whose estimated peak exceeds the memory available
  bool enforceBijectivity = true;       // optimize the harmonic map (--map optimized, Bijectivity.h)
  bool splitFlatElements = true;        // split tets flat by construction before solving
  int frame = 0;                        // vtkHTBoundaryPartition::Frames
  double frameRotation[3] = { 0, 0, 0 }; // degrees (ParaView's Transform Rotate), frame 2 only
  vtkSmartPointer<vtkPolyData> labels;  // a surface with a PatchId cell array, or null
  vtkSmartPointer<vtkPolyData> lockedLabels; // a surface with a LockedPatchId cell array
                                             // (-1 free, 0..5 locked), or null
  ProgressLine* progress = nullptr;     // the CLI's progress display, or null
  // The layout in a reference's frame carried over (vtkHTAlign, then Frame = Aligned):
  // with alignTo set and align != vtkHTAlign::None, the tet mesh is aligned onto alignTo
  // (a parameterized mesh with PartitionFrame) and frame is ignored.
  vtkSmartPointer<vtkUnstructuredGrid> alignTo;
  int align = 0;                                  // vtkHTAlign::Methods
  vtkSmartPointer<vtkPointSet> referenceLandmarks, landmarks; // align = Landmarks
};

struct ParameterizeResult
{
  vtkSmartPointer<vtkUnstructuredGrid> volume;  // tet mesh with u, v, w, UVW, PatchMask, ...
  vtkSmartPointer<vtkUnstructuredGrid> cuboid;  // the same in parameter space
  vtkSmartPointer<vtkPolyData> patches;         // boundary with PatchId
  double secondsTetrahedralize = 0, secondsPartition = 0, secondsForms = 0, secondsCuboid = 0;
  std::vector<std::string> warnings;
};

// The shape aligned onto reference by vtkHTAlign (method: vtkHTAlign::Methods): shape with
// the Alignment* fields and AlignedFrame. Null with error set on a failure; the filter's
// warnings are appended to warnings.
vtkSmartPointer<vtkPointSet> alignShape(vtkPointSet* shape, vtkUnstructuredGrid* reference,
  int method, vtkPointSet* referenceLandmarks, vtkPointSet* landmarks,
  std::vector<std::string>& warnings, std::string& error);

// Returns false with error set to the first failing stage's message. A .vtu input that
// already holds tetrahedra skips tetrahedralization.
bool parameterize(vtkPolyData* surface, vtkUnstructuredGrid* tets, const ParameterizeOptions& options,
  ParameterizeResult& result, std::string& error);

// Writes report.json of the parameterization.
bool writeParameterizeReport(const ParameterizeResult& result, double totalSeconds,
  const std::string& path, std::string& error);
