#include "Orientation.h"

#include <tetgen.h>

#include <mutex>

namespace ht
{
int orientation3d(const double* a, const double* b, const double* c, const double* d)
{
  static std::once_flag initialized;
  std::call_once(initialized, [] { exactinit(0, 0, 0, 1.0, 1.0, 1.0); });
  // Shewchuk's orient3d is positive when d lies below the plane of a, b, c seen
  // counter-clockwise, which is the negative of this project's convention.
  const double s = orient3d(const_cast<double*>(a), const_cast<double*>(b),
    const_cast<double*>(c), const_cast<double*>(d));
  return s < 0 ? 1 : (s > 0 ? -1 : 0);
}
}
