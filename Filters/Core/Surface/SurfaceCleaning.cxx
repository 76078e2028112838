#include "SurfaceCleaning.h"

#include <algorithm>
#include <array>
#include <numeric>

namespace ht
{
std::string SurfaceCleaning::summary() const
{
  std::string s;
  auto add = [&s](int count, const char* what) {
    if (count > 0)
      s += (s.empty() ? "" : ", ") + std::to_string(count) + " " + what;
  };
  add(this->mergedPoints, "coincident points merged");
  add(this->unreferencedPoints, "unreferenced points dropped");
  add(this->collapsedTriangles, "triangles with a repeated vertex dropped");
  return s;
}

SurfaceMesh cleanSurface(const SurfaceMesh& surface, SurfaceCleaning& report)
{
  report = SurfaceCleaning();
  const Eigen::Index np = surface.points.rows();
  std::vector<int> order(static_cast<size_t>(np));
  std::iota(order.begin(), order.end(), 0);
  auto key = [&surface](int i) {
    return std::array<double, 3>{ surface.points(i, 0), surface.points(i, 1), surface.points(i, 2) };
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<int> representative(static_cast<size_t>(np));
  for (size_t k = 0; k < order.size(); ++k)
  {
    const bool same = k > 0 && key(order[k]) == key(order[k - 1]);
    representative[size_t(order[k])] = same ? representative[size_t(order[k - 1])] : order[k];
  }

  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(size_t(surface.triangles.rows()));
  std::vector<char> used(static_cast<size_t>(np), 0);
  for (Eigen::Index f = 0; f < surface.triangles.rows(); ++f)
  {
    std::array<int, 3> t;
    for (int c = 0; c < 3; ++c)
      t[size_t(c)] = representative[size_t(surface.triangles(f, c))];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      ++report.collapsedTriangles;
      continue;
    }
    for (int v : t)
      used[size_t(v)] = 1;
    triangles.push_back(t);
    report.originalOfTriangle.push_back(int(f));
  }
  std::vector<int> newIndex(static_cast<size_t>(np), -1);
  for (Eigen::Index i = 0; i < np; ++i)
  {
    if (representative[size_t(i)] != i)
      ++report.mergedPoints;
    else if (used[size_t(i)])
    {
      newIndex[size_t(i)] = int(report.originalOfPoint.size());
      report.originalOfPoint.push_back(int(i));
    }
    else
      ++report.unreferencedPoints;
  }
  SurfaceMesh cleaned;
  cleaned.points.resize(Eigen::Index(report.originalOfPoint.size()), 3);
  for (size_t i = 0; i < report.originalOfPoint.size(); ++i)
    cleaned.points.row(Eigen::Index(i)) = surface.points.row(report.originalOfPoint[i]);
  cleaned.triangles.resize(Eigen::Index(triangles.size()), 3);
  for (size_t f = 0; f < triangles.size(); ++f)
    for (int c = 0; c < 3; ++c)
      cleaned.triangles(Eigen::Index(f), c) = newIndex[size_t(triangles[f][size_t(c)])];
  return cleaned;
}
}
