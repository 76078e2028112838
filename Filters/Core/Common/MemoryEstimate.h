// The memory a parameterization needs, estimated from the mesh size before meshing, and
// the memory the machine has: a target of ten times the vertices meant would otherwise
// run TetGen and the solves into the machine's memory until the kernel kills the process.
#pragma once

#include "Status.h"

namespace ht
{
// The map a parameterization ends with: the harmonic map, or the optimized one. Its
// Newton systems' factorization grows faster than the mesh (OptimizedDirect, the direct
// solver); an AMG hierarchy grows with it (OptimizedAmg). Optimized: the solver the
// optimizer picks by itself (MapOptimizationOptions::NewtonSolver::Automatic): AMG from
// kAmgVertices vertices on when built with hypre, else the direct one.
enum class MapKind
{
  Harmonic,
  Optimized,
  OptimizedDirect,
  OptimizedAmg
};

// About the vertex count from which the automatic solver is AMG: where the factorization's
// flops pass its threshold of 2e11. On armadillo they grow as the vertex count to the
// power 4.2 (6.1e10 at 95,203 vertices, 7.3e12 at 298,842), which puts it at 125k.
constexpr double kAmgVertices = 125000;

// Peak resident bytes of a parameterization (TetGen, partition, harmonic forms, cuboid map
// in one process) of a mesh of `vertices` vertices, measured (docs/decisions.md, section
// 26): for the harmonic map a fixed part plus a part per vertex; for the optimized map a
// fixed part plus a power of the count.
double estimatedPeakBytes(double vertices, MapKind map = MapKind::Harmonic);

// The memory that can be allocated without swapping out others, in bytes: MemAvailable of
// /proc/meminfo, or the free part of the cgroup's memory.max when that is less (a
// container's limit); HT_MEMORY_LIMIT (bytes) in the environment replaces both. Negative
// where none can be read (not Linux).
double availableMemoryBytes();

// Fails when the estimated peak for `vertices` exceeds the memory available, with both
// figures (and, for the optimized map, the harmonic map's); succeeds when the memory
// available is unknown.
Status checkMemoryFits(double vertices, MapKind map = MapKind::Harmonic);
}
