#include "ObjText.h"

#include "MeshFileScan.h"

#include <array>
#include <charconv>
#include <limits>
#include <string_view>
#include <vector>

namespace ht
{
namespace
{
// The vertex index of one face corner ("i", "i/t", "i//n", "i/t/n"), 0-based, or the reason
// it is none. Positive indices may refer to vertices further down the file (vtkOBJReader
// takes them); negative ones count back from the vertices read so far.
std::string parseCorner(std::string_view token, long long verticesSoFar, long long vertices,
  long long& zeroBased)
{
  const std::string quoted = "face corner '" + std::string(token) + "'";
  const std::string_view index = token.substr(0, token.find('/'));
  long long value = 0;
  const char* end = index.data() + index.size();
  const auto [ptr, error] = std::from_chars(index.data(), end, value);
  if (index.empty() || error != std::errc() || ptr != end)
    return quoted + " is not a vertex index";
  if (value == 0)
    return quoted + ": OBJ vertex indices start at 1";
  if (value > vertices)
    return quoted + " is out of range: the file has " + std::to_string(vertices) + " vertices";
  if (value < 0 && -value > verticesSoFar)
    return quoted + " counts back past the first vertex (" + std::to_string(verticesSoFar) +
      " read so far)";
  zeroBased = value > 0 ? value - 1 : verticesSoFar + value;
  return "";
}

// The text's lines, each without its newline.
template <typename Visit>
void forEachLine(std::string_view all, Visit visit)
{
  long long lineNumber = 0;
  for (size_t start = 0; start < all.size();)
  {
    size_t stop = all.find('\n', start);
    if (stop == std::string_view::npos)
      stop = all.size();
    if (!visit(all.substr(start, stop - start), ++lineNumber))
      return;
    start = stop + 1;
  }
}
}

Status parseObjText(const std::string& text, SurfaceMesh& mesh, ObjTextReport& report)
{
  report = ObjTextReport();
  mesh = SurfaceMesh();
  const std::string_view all(text);
  long long vertices = 0;
  forEachLine(all, [&](std::string_view line, long long) {
    size_t pos = 0;
    vertices += nextToken(line, pos) == "v";
    return true;
  });
  if (vertices > std::numeric_limits<int>::max())
    return Status::failure("OBJ: too many vertices (" + std::to_string(vertices) + ")");

  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> corners;
  Status status;
  forEachLine(all, [&](std::string_view line, long long lineNumber) {
    const auto fail = [&](const std::string& why) {
      status = Status::failure("OBJ line " + std::to_string(lineNumber) + ": " + why);
      return false;
    };
    size_t pos = 0;
    const std::string_view keyword = nextToken(line, pos);
    if (keyword.empty() || keyword.front() == '#')
      return true;
    if (keyword == "v")
    {
      std::array<double, 3> p{};
      for (int d = 0; d < 3; ++d)
      {
        const std::string_view token = nextToken(line, pos);
        if (token.empty() || token.front() == '#')
          return fail("a vertex needs three coordinates, this one has " + std::to_string(d));
        const std::string defect = parseFiniteNumber(token, p[size_t(d)]);
        if (!defect.empty())
          return fail(std::string("the vertex's ") + "xyz"[d] + " coordinate " + defect);
      }
      points.push_back(p);
      ++report.vertexLines;
    }
    else if (keyword == "f")
    {
      corners.clear();
      for (std::string_view token = nextToken(line, pos); !token.empty() && token.front() != '#';
           token = nextToken(line, pos))
      {
        long long index = -1;
        const std::string defect = parseCorner(token, (long long)points.size(), vertices, index);
        if (!defect.empty())
          return fail(defect);
        corners.push_back(int(index));
      }
      if (corners.size() < 3)
        return fail("a face needs at least three corners, this one has " + std::to_string(corners.size()));
      for (size_t k = 1; k + 1 < corners.size(); ++k)
        triangles.push_back({ corners[0], corners[k], corners[k + 1] });
      report.polygons += corners.size() > 3;
      ++report.faceLines;
    }
    else if (keyword == "l")
      ++report.lineElements;
    else if (keyword == "p")
      ++report.pointElements;
    else
      ++report.ignoredLines;
    return true;
  });
  if (!status)
    return status;
  mesh.points.resize(Eigen::Index(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i)
    for (int d = 0; d < 3; ++d)
      mesh.points(Eigen::Index(i), d) = points[i][size_t(d)];
  mesh.triangles.resize(Eigen::Index(triangles.size()), 3);
  for (size_t f = 0; f < triangles.size(); ++f)
    for (int c = 0; c < 3; ++c)
      mesh.triangles(Eigen::Index(f), c) = triangles[f][size_t(c)];
  return Status::success();
}
}
