// The CLI's reading and writing: meshes by file extension, label and landmark files, VTK
// XML files, and an output folder whose files appear together or not at all.
#pragma once

#include "vtkSmartPointer.h"

#include <filesystem>
#include <string>
#include <vector>

class vtkDataObject;
class vtkPointSet;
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

// Labels from --patches (arrayName "PatchId") or --locked-patches ("LockedPatchId"): a
// .txt with one integer per cell of surface (surface shallow-copied with the labels as
// that cell array), or a surface file holding the cell array. option names the option in
// messages. Null with error set when the file cannot be read, has a non-integer entry,
// the wrong count or no such array; the values themselves are checked by the partition
// filter, which names the first bad one.
vtkSmartPointer<vtkPolyData> readLabels(const std::string& path, const char* option,
  const char* arrayName, vtkPolyData* surface, std::string& error);

// Landmarks: a .csv of x,y,z lines (ht::readLandmarks), or any mesh file whose points are
// taken in order. Null with error set otherwise.
vtkSmartPointer<vtkPointSet> readLandmarkFile(const std::string& path, std::string& error);

// .vtp for polydata, .vtu otherwise (appended, LZ4); false with error set on a failure.
bool writeXml(vtkDataObject* data, const std::string& path, std::string& error);

// Files are written under temporary names (stage) and renamed together at the end
// (commit), so a failed run leaves nothing half-written in the output folder: what was
// staged and not committed is removed with the object.
class OutputDirectory
{
public:
  explicit OutputDirectory(std::filesystem::path dir);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  // Creates the folder and its parents; false with error set when it cannot.
  bool create(std::string& error);
  // The path to write `file` (a name inside the folder) to now.
  std::string stage(const std::string& file);
  // Renames every staged file into place; false with error set on the first that fails.
  bool commit(std::string& error);

private:
  std::filesystem::path temporary(const std::string& file) const;
  std::filesystem::path Dir;
  std::vector<std::string> Pending;
};
