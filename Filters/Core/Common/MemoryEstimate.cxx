#include "MemoryEstimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace ht
{
namespace
{
// Peak resident memory of `harmonic-transfer parameterize --map harmonic` on bunny (GNU
// time's maximum resident set size): 210 MB at 49,189 vertices, 346 MB at 100,682, 627 MB
// at 203,933; the line through the first and the last. At 410,391 vertices it predicts
// 1,185 MB for the 1,053 MB measured: the per-vertex part falls with size, so the line
// errs on the safe side above the sizes it was fitted on (docs/decisions.md, section 26).
constexpr double kFixedBytes = 77e6;
constexpr double kBytesPerVertex = 2700;
// The optimized map (the default): the same fixed part plus a n^b, the power through the
// peaks of `parameterize` on bunny at 12,627 and 49,189 vertices (360 and 1,954 MB; at
// 23,370 it predicts 744 MB for the 736 measured; section 26). The Newton systems'
// Cholesky factor fills in like a 3D mesh's, faster than the vertex count.
constexpr double kOptimizedExponent = 1.39;
constexpr double kOptimizedFactor = 561.0;
// The optimized map with the AMG hierarchy: the fixed part plus a part per vertex through
// armadillo's peak at 1M vertices in its first Newton step (7.10 GB resident; the whole
// run's peak at 298,842 vertices rose 0.8 % from the 4th step to its end), with 1 % more.
// At 298,842 vertices it predicts 2,199 MB for the 1,998 measured, at 95,203 753 MB for
// 592: on the safe side (section 25, "Session 14"; session 12's code took 10 kB a vertex).
constexpr double kAmgBytesPerVertex = 7100;

MapKind solverOf(double vertices, MapKind map)
{
  if (map != MapKind::Optimized)
    return map;
#ifdef HT_HAVE_HYPRE
  return vertices >= kAmgVertices ? MapKind::OptimizedAmg : MapKind::OptimizedDirect;
#else
  (void)vertices;
  return MapKind::OptimizedDirect;
#endif
}

std::string gigabytes(double bytes)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
  return text;
}
}

double estimatedPeakBytes(double vertices, MapKind map)
{
  vertices = std::max(0.0, vertices);
  switch (solverOf(vertices, map))
  {
    case MapKind::OptimizedDirect:
      return kFixedBytes + kOptimizedFactor * std::pow(vertices, kOptimizedExponent);
    case MapKind::OptimizedAmg:
      return kFixedBytes + kAmgBytesPerVertex * vertices;
    default:
      return kFixedBytes + kBytesPerVertex * vertices;
  }
}

double availableMemoryBytes()
{
  // HT_MEMORY_LIMIT (bytes) stands for what the machine has: a job's share, or a test's.
  if (const char* text = std::getenv("HT_MEMORY_LIMIT"))
  {
    char* end = nullptr;
    const double limit = std::strtod(text, &end);
    if (end != text && limit > 0)
      return limit;
  }
  double available = -1.0;
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line))
  {
    std::istringstream fields(line);
    std::string key;
    double kilobytes = 0;
    if (fields >> key >> kilobytes && key == "MemAvailable:")
    {
      available = kilobytes * 1024.0;
      break;
    }
  }
  // In a container (cgroup v2) the limit is the group's, which MemAvailable does not show.
  std::ifstream maxFile("/sys/fs/cgroup/memory.max"), currentFile("/sys/fs/cgroup/memory.current");
  std::string maxText;
  double current = 0;
  if (maxFile >> maxText && maxText != "max" && currentFile >> current)
  {
    const double groupFree = std::max(0.0, std::strtod(maxText.c_str(), nullptr) - current);
    available = available < 0 ? groupFree : std::min(available, groupFree);
  }
  return available;
}

Status checkMemoryFits(double vertices, MapKind map)
{
  const double needed = estimatedPeakBytes(vertices, map);
  const double available = availableMemoryBytes();
  if (available < 0 || needed <= available)
    return Status::success();
  std::ostringstream text;
  text.precision(3);
  text << "not enough memory: a mesh of about " << (long long)vertices << " vertices needs about "
       << gigabytes(needed);
  if (map != MapKind::Harmonic)
    text << " with the optimized map (measured; the harmonic map, --map harmonic or Enforce "
            "Bijectivity off, about "
         << gigabytes(estimatedPeakBytes(vertices, MapKind::Harmonic)) << ")";
  else
    text << " (" << kBytesPerVertex / 1e3 << " kB per vertex, measured)";
  text << " and " << gigabytes(available)
       << " are available; ask for fewer vertices, or ignore the memory estimate "
          "(--ignore-memory-estimate; ParaView: Ignore Memory Estimate)";
  return Status::failure(text.str());
}
}
