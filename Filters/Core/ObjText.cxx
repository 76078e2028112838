#include "ObjText.h"

#include <array>
#include <charconv>
#include <limits>
#include <string_view>
#include <vector>

namespace ht
{
namespace
{
bool isSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// The next whitespace-separated token of [pos, end), advancing pos past it.
std::string_view nextToken(std::string_view line, size_t& pos)
{
  while (pos < line.size() && isSpace(line[pos]))
    ++pos;
  const size_t start = pos;
  while (pos < line.size() && !isSpace(line[pos]))
    ++pos;
  return line.substr(start, pos - start);
}

bool parseDouble(std::string_view token, double& value)
{
  if (!token.empty() && token.front() == '+') // from_chars takes no leading '+'
    token.remove_prefix(1);
  const char* end = token.data() + token.size();
  const auto [ptr, error] = std::from_chars(token.data(), end, value);
  return error == std::errc() && ptr == end && !token.empty();
}

// The vertex index of one face corner ("i", "i/t", "i//n", "i/t/n"), 0-based, or -1.
long long parseCorner(std::string_view token, long long verticesSoFar)
{
  const size_t slash = token.find('/');
  std::string_view index = token.substr(0, slash);
  long long value = 0;
  const char* end = index.data() + index.size();
  const auto [ptr, error] = std::from_chars(index.data(), end, value);
  if (index.empty() || error != std::errc() || ptr != end || value == 0)
    return -1;
  const long long zeroBased = value > 0 ? value - 1 : verticesSoFar + value;
  return zeroBased >= 0 && zeroBased < verticesSoFar ? zeroBased : -1;
}
}

Status parseObjText(const std::string& text, SurfaceMesh& mesh, ObjTextReport& report)
{
  report = ObjTextReport();
  mesh = SurfaceMesh();
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> corners;
  const std::string_view all(text);
  long long lineNumber = 0;
  for (size_t start = 0; start < all.size();)
  {
    size_t stop = all.find('\n', start);
    if (stop == std::string_view::npos)
      stop = all.size();
    const std::string_view line = all.substr(start, stop - start);
    start = stop + 1;
    ++lineNumber;
    const std::string where = "OBJ line " + std::to_string(lineNumber) + ": ";

    size_t pos = 0;
    const std::string_view keyword = nextToken(line, pos);
    if (keyword.empty() || keyword.front() == '#')
      continue;
    if (keyword == "v")
    {
      std::array<double, 3> p{};
      for (double& x : p)
        if (!parseDouble(nextToken(line, pos), x))
          return Status::failure(where + "a vertex needs three numbers");
      if (points.size() >= size_t(std::numeric_limits<int>::max()))
        return Status::failure(where + "too many vertices");
      points.push_back(p);
      ++report.vertexLines;
    }
    else if (keyword == "f")
    {
      corners.clear();
      for (std::string_view token = nextToken(line, pos); !token.empty();
           token = nextToken(line, pos))
      {
        if (token.front() == '#')
          break;
        const long long index = parseCorner(token, (long long)points.size());
        if (index < 0)
          return Status::failure(where + "face corner '" + std::string(token) +
            "' is not a vertex index in 1.." + std::to_string(points.size()));
        corners.push_back(int(index));
      }
      if (corners.size() < 3)
        return Status::failure(where + "a face needs at least three corners");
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
  }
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
