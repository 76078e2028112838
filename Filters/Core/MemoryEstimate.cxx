#include "MemoryEstimate.h"

#include <cstdio>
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

std::string gigabytes(double bytes)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
  return text;
}
}

double estimatedPeakBytes(double vertices)
{
  return kFixedBytes + kBytesPerVertex * vertices;
}

double availableMemoryBytes()
{
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line))
  {
    std::istringstream fields(line);
    std::string key;
    double kilobytes = 0;
    if (fields >> key >> kilobytes && key == "MemAvailable:")
      return kilobytes * 1024.0;
  }
  return -1.0;
}

Status checkMemoryFits(double vertices)
{
  const double needed = estimatedPeakBytes(vertices);
  const double available = availableMemoryBytes();
  if (available < 0 || needed <= available)
    return Status::success();
  std::ostringstream text;
  text.precision(3);
  text << "not enough memory: a mesh of about " << (long long)vertices << " vertices needs about "
       << gigabytes(needed) << " (" << kBytesPerVertex / 1e3
       << " kB per vertex, measured) and " << gigabytes(available)
       << " are available; ask for fewer vertices, or ignore the memory estimate "
          "(--ignore-memory-estimate; ParaView: Ignore Memory Estimate)";
  return Status::failure(text.str());
}
}
