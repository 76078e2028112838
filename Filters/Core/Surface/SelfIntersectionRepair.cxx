// The one translation unit that includes CGAL (its headers compile slowly).
#include "SurfacePreparation.h"

#ifdef HT_HAVE_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <map>
#include <vector>
#endif

namespace ht
{
#ifdef HT_HAVE_CGAL
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

Mesh toCgal(const SurfaceMesh& surface)
{
  std::vector<Kernel::Point_3> points;
  for (Eigen::Index i = 0; i < surface.points.rows(); ++i)
    points.emplace_back(surface.points(i, 0), surface.points(i, 1), surface.points(i, 2));
  std::vector<std::array<std::size_t, 3>> faces;
  for (Eigen::Index f = 0; f < surface.triangles.rows(); ++f)
    faces.push_back({ std::size_t(surface.triangles(f, 0)), std::size_t(surface.triangles(f, 1)),
      std::size_t(surface.triangles(f, 2)) });
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, mesh);
  return mesh;
}
}

Status repairSelfIntersections(SurfaceMesh& surface, double& hausdorff)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const Mesh original = toCgal(surface);
  Mesh mesh = original;
  bool done = false;
  try
  {
    done = PMP::experimental::remove_self_intersections(mesh, CGAL::parameters::preserve_genus(true));
  }
  catch (const std::exception& e)
  {
    return Status::failure(std::string("the self-intersection repair failed: ") + e.what());
  }
  if (!done || PMP::does_self_intersect(mesh))
    return Status::failure("the self-intersection repair could not remove every crossing");
  hausdorff = PMP::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
    original, mesh, CGAL::parameters::number_of_points_per_area_unit(4000.0 / PMP::area(original)),
    CGAL::parameters::number_of_points_per_area_unit(4000.0 / PMP::area(mesh)));

  std::map<Mesh::Vertex_index, int> index;
  SurfaceMesh repaired;
  repaired.points.resize(Eigen::Index(mesh.number_of_vertices()), 3);
  int next = 0;
  for (Mesh::Vertex_index v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    repaired.points.row(next) << p.x(), p.y(), p.z();
    index[v] = next++;
  }
  repaired.triangles.resize(Eigen::Index(mesh.number_of_faces()), 3);
  int f = 0;
  for (Mesh::Face_index face : mesh.faces())
  {
    int k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(face), mesh))
      if (k < 3)
        repaired.triangles(f, k++) = index[v];
    if (k != 3)
      return Status::failure("the self-intersection repair produced a non-triangle face");
    ++f;
  }
  surface = repaired;
  return Status::success();
}
#else
Status repairSelfIntersections(SurfaceMesh&, double&)
{
  return Status::failure("self-intersection repair needs CGAL, which this build does not have "
                         "(install libcgal-dev and rebuild)");
}
#endif
}
