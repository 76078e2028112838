// All copies between VTK data objects and the core's Eigen containers.
#ifndef vtkHTCoreAdapter_h
#define vtkHTCoreAdapter_h

#include "Mesh.h"
#include "Status.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkFieldData;
class vtkPointSet;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace vtkHTCoreAdapter
{
// Triangles of a vtkPolyData (polygons fan-triangulated; triangle strips split).
// Fails when there are no polygons or when lines or vertices are all it has.
// cellOfTriangle (optional) receives the input cell id of each triangle.
ht::Status toSurface(vtkPolyData* input, ht::SurfaceMesh& surface, std::string* warning = nullptr,
  std::vector<vtkIdType>* cellOfTriangle = nullptr);

// The tetrahedra of an unstructured grid; fails when it holds other cell types.
ht::Status toTetMesh(vtkUnstructuredGrid* input, ht::TetMesh& mesh);

// A new unstructured grid of tets on the given points.
void fromTetMesh(const ht::Points& points, const ht::Tets& tets, vtkUnstructuredGrid* output);

// A point array of the given name read into a vector (first component), or empty.
std::vector<double> pointValues(vtkPointSet* data, const char* name);

// #V point array with one value per vertex.
void addPointArray(vtkPointSet* data, const char* name, const double* values, vtkIdType count);
void addPointArray(vtkPointSet* data, const char* name, const ht::Points& values);
void addCellArray(vtkPointSet* data, const char* name, const ht::Points& values);
void addCellArray(vtkPointSet* data, const char* name, const Eigen::VectorXd& values); // one component
// The cell arrays FormU, FormV, FormW: the gradients of the potentials u, v, w on each tet.
void addFormGradients(vtkPointSet* data, const ht::TetMesh& mesh, const Eigen::VectorXd& u,
  const Eigen::VectorXd& v, const Eigen::VectorXd& w);

void setField(vtkFieldData* fields, const char* name, double value);
void setField(vtkFieldData* fields, const char* name, const std::string& value);
// One tuple of count components (a frame, a matrix, a vector), replacing any array of that name.
void setFieldTuple(vtkFieldData* fields, const char* name, const double* values, int count);
double getField(vtkFieldData* fields, const char* name, double fallback);

// The filter's name in ParaView's menu from its class name: "vtkHTCuboidMap" -> "HT Cuboid Map"
// (other names are returned as they are).
std::string menuLabel(const char* className);

// Sets the progress text that ParaView's status bar shows next to the progress bar:
// "HT Cuboid Map: integrate" (the filter's menu label and the stage, when there is one).
void setProgressText(vtkAlgorithm* algorithm, const char* stage);

// A progress callback reporting through algorithm->UpdateProgress between first and
// last, and honouring abort requests (algorithm->CheckAbort(): its AbortExecute flag, set
// by ParaView's cancel, or an aborted upstream filter). A core function given it returns
// the failure "cancelled" when asked to stop.
ht::ProgressCallback progressOf(vtkAlgorithm* algorithm, double first = 0.0, double last = 1.0);

// Reports that the stage named `stage` starts at `fraction` of the filter's run; false when
// the filter is asked to stop (the filter then reports the cancellation and returns 0).
bool reportStage(vtkAlgorithm* algorithm, double fraction, const char* stage);
}

#endif
