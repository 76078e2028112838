#include "PrepareSurfaceCheck.h"

#include "ObjText.h"
#include "SurfacePreparation.h"
#include "Tetrahedralize.h"

namespace ht::fuzz
{
namespace
{
// Surfaces up to this many triangles are meshed (TetGen on a few hundred takes milliseconds).
constexpr Eigen::Index kMaxTrianglesToMesh = 400;

std::string messageProblem(const Status& status)
{
  if (status.message.empty())
    return "a failure has no message";
  if (status.message.find('\n') != std::string::npos)
    return "a failure message is not one line: " + status.message;
  return "";
}
}

std::string checkPrepareSurface(const std::string& text, std::string* outcome)
{
  std::string ignored;
  std::string& said = outcome ? *outcome : ignored;
  SurfaceMesh surface;
  ObjTextReport read;
  Status ok = parseObjText(text, surface, read);
  if (!ok)
  {
    said = ok.message;
    if (ok.message.rfind("OBJ line ", 0) != 0 && ok.message.rfind("OBJ: ", 0) != 0)
      return "a refused OBJ text does not name its line: " + ok.message;
    return messageProblem(ok);
  }
  if (!surface.points.allFinite())
    return "parseObjText accepted a NaN or infinite coordinate";
  const Eigen::Index inputPoints = surface.points.rows();
  const Eigen::Index inputTriangles = surface.triangles.rows();

  SurfacePreparationOptions options;
  options.keepLargestComponent = text.find("#largest") != std::string::npos;
  options.repairSelfIntersections = text.find("#repair") != std::string::npos;
  SurfacePreparationReport report;
  ok = prepareSurface(surface, options, report);
  if (!ok)
    return said = ok.message, messageProblem(ok);

  said = "accepted";
  const SurfaceTopology topo = measureSurfaceTopology(surface);
  if (topo.boundaryEdges != 0)
    return "an accepted surface has " + std::to_string(topo.boundaryEdges) + " boundary edges";
  if (topo.nonManifoldEdges != 0)
    return "an accepted surface has non-manifold edges";
  if (countNonManifoldVertices(surface) != 0)
    return "an accepted surface has non-manifold vertices";
  if (topo.components != 1)
    return "an accepted surface has " + std::to_string(topo.components) + " components";
  if (topo.eulerCharacteristic != 2)
    return "an accepted surface has Euler characteristic " + std::to_string(topo.eulerCharacteristic);
  if (topo.degenerateTriangles != 0)
    return "an accepted surface has degenerate triangles";
  if (!(topo.signedVolume > 0))
    return "an accepted surface has signed volume " + std::to_string(topo.signedVolume);
  if (report.selfIntersectionsLeft != 0 || findSelfIntersections(surface).pairs != 0)
    return "an accepted surface crosses itself";
  if (report.cleaning.originalOfPoint.size() != size_t(surface.points.rows()) ||
    report.cleaning.originalOfTriangle.size() != size_t(surface.triangles.rows()))
    return "the maps back to the input do not cover the surface";
  for (int p : report.cleaning.originalOfPoint)
    if (p < -1 || p >= inputPoints)
      return "a point maps back out of the input";
  for (int t : report.cleaning.originalOfTriangle)
    if (t < -1 || t >= inputTriangles)
      return "a triangle maps back out of the input";

  if (surface.triangles.rows() > kMaxTrianglesToMesh || text.find("#nomesh") != std::string::npos)
    return "";
  TetrahedralizeOptions meshing;
  meshing.targetVertices = 200;
  TetrahedralizeResult result;
  ok = tetrahedralize(surface, meshing, result);
  if (!ok)
    return said = ok.message, messageProblem(ok);
  said = "meshed";
  const TetMesh& mesh = result.mesh;
  if (mesh.tets.rows() == 0)
    return "a mesh has no tets";
  if (mesh.tets.minCoeff() < 0 || mesh.tets.maxCoeff() >= mesh.points.rows())
    return "a tet corner is not a mesh point";
  if (result.surfacePointOfVertex.size() != size_t(mesh.points.rows()))
    return "the surface index does not cover the mesh points";
  return "";
}
}
