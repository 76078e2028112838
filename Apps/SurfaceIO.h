// Reading meshes by file extension and writing VTK XML files.
#pragma once

#include "vtkSmartPointer.h"

#include <string>

class vtkDataObject;
class vtkPolyData;
class vtkUnstructuredGrid;

// Reads .obj, .stl, .ply, .vtp, .vtk (polydata) or .vtu. Returns null and sets error, one
// line naming the file, when it is missing, unreadable, of an unknown type or empty, when
// the scan of its text or bytes finds what the VTK reader would read silently
// (MeshFileScan.h, ObjText.h: the line or the element and the defect), when the reader
// fails, and when what it read has a NaN or infinite coordinate, a cell on a point it
// does not have or a polygon of fewer than three points.
vtkSmartPointer<vtkDataObject> readMesh(const std::string& path, std::string& error);

// A surface as polydata: polydata as is, an unstructured grid of tets by its boundary,
// other grids by their polygonal cells.
vtkSmartPointer<vtkPolyData> asSurface(vtkDataObject* data);

bool writeXml(vtkDataObject* data, const std::string& path, std::string& error);
