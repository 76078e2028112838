// The memory a parameterization needs, estimated from the mesh size before meshing, and
// the memory the machine has: a target of ten times the vertices meant would otherwise
// run TetGen and the solves into the machine's memory until the kernel kills the process.
#pragma once

#include "Status.h"

namespace ht
{
// Peak resident bytes of a parameterization (TetGen, partition, harmonic forms, cuboid map
// in one process) of a mesh of `vertices` vertices: a fixed part plus a part per vertex,
// both measured (docs/decisions.md, section 26).
double estimatedPeakBytes(double vertices);

// MemAvailable of /proc/meminfo in bytes: what can be allocated without swapping out
// others. Negative where it cannot be read (not Linux).
double availableMemoryBytes();

// Fails when the estimated peak for `vertices` exceeds the memory available, with both
// figures; succeeds when the memory available is unknown.
Status checkMemoryFits(double vertices);
}
