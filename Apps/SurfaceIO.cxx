#include "SurfaceIO.h"

#include "Alignment.h"
#include "MeshFileScan.h"
#include "MessageCollector.h"
#include "ObjText.h"
#include "SurfaceChecks.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkOBJReader.h"
#include "vtkIntArray.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{
std::string extensionOf(const std::string& path)
{
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext;
}

template <typename Reader>
vtkSmartPointer<vtkDataObject> run(const std::string& path, std::string& error)
{
  vtkNew<Reader> reader;
  MessageCollector messages;
  messages.watchErrors(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (!messages.errors.empty())
  {
    // The first error on one line.
    std::string line = messages.errors.front();
    std::replace(line.begin(), line.end(), '\n', ' ');
    error = "the reader failed: " + line;
    return nullptr;
  }
  return reader->GetOutputDataObject(0);
}

// The first cell of `cells` with fewer than minimumSize points or on a point the mesh does
// not have, or "". firstId: the data set's id of its first cell.
std::string checkCells(vtkCellArray* cells, vtkIdType firstId, vtkIdType points, int minimumSize,
  const char* kind)
{
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    const vtkIdType cell = firstId + it->GetCurrentCellId();
    if (n < minimumSize)
      return "cell " + std::to_string(cell) + " is a " + kind + " of " + std::to_string(n) +
        " points (at least " + std::to_string(minimumSize) + " needed)";
    for (vtkIdType k = 0; k < n; ++k)
      if (ids[k] < 0 || ids[k] >= points)
        return "cell " + std::to_string(cell) + " refers to point " + std::to_string(ids[k]) +
          ", not one of the " + std::to_string(points) + " points";
  }
  return "";
}

// What the readers let through: a point with a NaN or infinite coordinate (the core's one
// check of it), a cell on a point the mesh does not have, a polygon of fewer than three
// points. "" or the defect.
std::string checkRead(vtkDataSet* set)
{
  const vtkIdType np = set->GetNumberOfPoints();
  ht::Points points(np, 3);
  for (vtkIdType i = 0; i < np; ++i)
    set->GetPoint(i, &points(i, 0));
  if (const ht::Status finite = ht::checkFiniteCoordinates(points); !finite)
    return finite.message;
  if (auto* poly = vtkPolyData::SafeDownCast(set))
  {
    const vtkIdType verts = poly->GetNumberOfVerts(), lines = poly->GetNumberOfLines();
    std::string defect = checkCells(poly->GetVerts(), 0, np, 1, "vertex cell");
    if (defect.empty())
      defect = checkCells(poly->GetLines(), verts, np, 2, "line");
    if (defect.empty())
      defect = checkCells(poly->GetPolys(), verts + lines, np, 3, "polygon");
    if (defect.empty())
      defect = checkCells(poly->GetStrips(), verts + lines + poly->GetNumberOfPolys(), np, 3, "strip");
    return defect;
  }
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(set))
  {
    if (!grid->GetCells())
      return "";
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      grid->GetCellPoints(c, n, ids);
      const int type = grid->GetCellType(c);
      const vtkIdType wanted = type == VTK_TETRA ? 4 : type == VTK_TRIANGLE ? 3 : 0;
      if ((wanted && n != wanted) || (type == VTK_POLYGON && n < 3))
        return "cell " + std::to_string(c) + " has " + std::to_string(n) + " points, wrong for its type";
      for (vtkIdType k = 0; k < n; ++k)
        if (ids[k] < 0 || ids[k] >= np)
          return "cell " + std::to_string(c) + " refers to point " + std::to_string(ids[k]) +
            ", not one of the " + std::to_string(np) + " points";
    }
  }
  return "";
}

// The scan of the file's text or bytes for what its reader would take silently.
ht::Status scanFile(const std::string& ext, const std::string& bytes)
{
  if (ext == "obj")
  {
    ht::SurfaceMesh ignored;
    ht::ObjTextReport report;
    return ht::parseObjText(bytes, ignored, report);
  }
  if (ext == "stl")
    return ht::scanStl(bytes);
  if (ext == "ply")
    return ht::scanPly(bytes);
  if (ext == "vtk")
    return ht::scanLegacyVtk(bytes);
  return ht::Status::success();
}
}

vtkSmartPointer<vtkDataObject> readMesh(const std::string& path, std::string& error)
{
  std::ifstream probe(path, std::ios::binary);
  if (!probe)
  {
    error = "cannot open '" + path + "': no such file or not readable";
    return nullptr;
  }
  if (probe.peek() == std::ifstream::traits_type::eof())
  {
    error = "'" + path + "' is empty";
    return nullptr;
  }
  const std::string ext = extensionOf(path);
  if (ext != "obj" && ext != "stl" && ext != "ply" && ext != "vtp" && ext != "vtk" && ext != "vtu")
  {
    error = "'" + path + "' has an unknown extension (use .obj, .stl, .ply, .vtp, .vtk or .vtu)";
    return nullptr;
  }
  std::ostringstream bytes;
  bytes << probe.rdbuf();
  if (const ht::Status scanned = scanFile(ext, bytes.str()); !scanned)
  {
    error = "'" + path + "'" + (scanned.message.rfind("holds no mesh", 0) == 0 ? " " : ": ") +
      scanned.message;
    return nullptr;
  }
  vtkSmartPointer<vtkDataObject> data;
  if (ext == "obj")
    data = run<vtkOBJReader>(path, error);
  else if (ext == "stl")
    data = run<vtkSTLReader>(path, error);
  else if (ext == "ply")
    data = run<vtkPLYReader>(path, error);
  else if (ext == "vtp")
    data = run<vtkXMLPolyDataReader>(path, error);
  else if (ext == "vtk")
    data = run<vtkPolyDataReader>(path, error);
  else
    data = run<vtkXMLUnstructuredGridReader>(path, error);
  vtkDataSet* set = vtkDataSet::SafeDownCast(data);
  if (!error.empty() || !set || set->GetNumberOfPoints() == 0)
  {
    error = "'" + path + "' holds no mesh (" + (error.empty() ? "no points could be read" : error) + ")";
    return nullptr;
  }
  if (const std::string defect = checkRead(set); !defect.empty())
  {
    error = "'" + path + "': " + defect;
    return nullptr;
  }
  return data;
}

vtkSmartPointer<vtkPolyData> asSurface(vtkDataObject* data)
{
  if (auto* poly = vtkPolyData::SafeDownCast(data))
    return poly;
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(data);
  surface->Update();
  return surface->GetOutput();
}

bool writeXml(vtkDataObject* data, const std::string& path, std::string& error)
{
  int ok = 0;
  if (vtkPolyData::SafeDownCast(data))
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(data);
    writer->SetFileName(path.c_str());
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToLZ4();
    ok = writer->Write();
  }
  else
  {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(data);
    writer->SetFileName(path.c_str());
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToLZ4();
    ok = writer->Write();
  }
  if (!ok)
    error = "cannot write '" + path + "'";
  return ok != 0;
}

vtkSmartPointer<vtkPolyData> readLabels(const std::string& path, const char* option,
  const char* arrayName, vtkPolyData* surface, std::string& error)
{
  if (path.size() > 4 && path.substr(path.size() - 4) == ".txt")
  {
    std::ifstream in(path);
    if (!in)
    {
      error = "cannot open the " + std::string(option) + " file '" + path + "'";
      return nullptr;
    }
    vtkNew<vtkIntArray> labels;
    labels->SetName(arrayName);
    int label;
    while (in >> label)
      labels->InsertNextValue(label);
    if (!in.eof())
    {
      error = "the " + std::string(option) + " file '" + path + "' has a non-integer entry after " +
        std::to_string(labels->GetNumberOfTuples()) + " labels";
      return nullptr;
    }
    if (labels->GetNumberOfTuples() != surface->GetNumberOfCells())
    {
      error = "the " + std::string(option) + " file has " +
        std::to_string(labels->GetNumberOfTuples()) + " labels for " +
        std::to_string(surface->GetNumberOfCells()) + " input cells";
      return nullptr;
    }
    auto labelled = vtkSmartPointer<vtkPolyData>::New();
    labelled->ShallowCopy(surface);
    labelled->GetCellData()->AddArray(labels);
    return labelled;
  }
  vtkSmartPointer<vtkDataObject> data = readMesh(path, error);
  if (!data)
    return nullptr;
  vtkSmartPointer<vtkPolyData> labelled = asSurface(data);
  if (!labelled->GetCellData()->GetArray(arrayName))
  {
    error = "the " + std::string(option) + " file '" + path + "' has no " + arrayName +
      " cell array";
    return nullptr;
  }
  return labelled;
}

vtkSmartPointer<vtkPointSet> readLandmarkFile(const std::string& path, std::string& error)
{
  if (path.size() > 4 && path.substr(path.size() - 4) == ".csv")
  {
    std::ifstream in(path);
    if (!in)
    {
      error = "cannot open the landmark file '" + path + "'";
      return nullptr;
    }
    ht::Points points;
    const ht::Status ok = ht::readLandmarks(in, "'" + path + "'", points);
    if (!ok)
    {
      error = ok.message;
      return nullptr;
    }
    vtkNew<vtkPoints> vtkpoints;
    vtkpoints->SetDataTypeToDouble();
    for (Eigen::Index i = 0; i < points.rows(); ++i)
      vtkpoints->InsertNextPoint(points(i, 0), points(i, 1), points(i, 2));
    auto set = vtkSmartPointer<vtkPolyData>::New();
    set->SetPoints(vtkpoints);
    return set;
  }
  vtkSmartPointer<vtkDataObject> data = readMesh(path, error);
  auto* points = vtkPointSet::SafeDownCast(data);
  if (!points)
  {
    if (data)
      error = "the landmark file '" + path + "' holds no points";
    return nullptr;
  }
  return points;
}

OutputDirectory::OutputDirectory(std::filesystem::path dir)
  : Dir(std::move(dir))
{
}

OutputDirectory::~OutputDirectory()
{
  for (const auto& file : this->Pending)
  {
    std::error_code ignored;
    std::filesystem::remove(this->temporary(file), ignored);
  }
}

bool OutputDirectory::create(std::string& error)
{
  std::error_code code;
  std::filesystem::create_directories(this->Dir, code);
  if (code)
    error = "cannot create the output directory '" + this->Dir.string() + "': " + code.message();
  return !code;
}

std::string OutputDirectory::stage(const std::string& file)
{
  this->Pending.push_back(file);
  return this->temporary(file).string();
}

bool OutputDirectory::commit(std::string& error)
{
  for (const auto& file : this->Pending)
  {
    std::error_code code;
    std::filesystem::rename(this->temporary(file), this->Dir / file, code);
    if (code)
    {
      error = "cannot move " + file + " into place: " + code.message();
      return false;
    }
  }
  this->Pending.clear();
  return true;
}

std::filesystem::path OutputDirectory::temporary(const std::string& file) const
{
  return this->Dir / ("." + file + ".partial");
}
