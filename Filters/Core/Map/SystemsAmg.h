// A BoomerAMG hierarchy (hypre) for the map optimizer's Newton systems: the preconditioner
// of their conjugate gradients where a factorization costs too much (MapOptimization.h,
// NewtonSolver::Amg). The unknowns are coordinates of vertices, coupled across x, y and z,
// so the hierarchy is built by hypre's unknown approach: each unknown's coordinate is its
// function, coarsened and interpolated within its function (docs/decisions.md, section 25,
// "Session 12"). Without hypre (HT_HAVE_HYPRE) available() is false and setup() fails.
#pragma once

#include "Status.h"

#include <Eigen/Sparse>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ht
{
class SystemsAmg
{
public:
  SystemsAmg();
  ~SystemsAmg();
  SystemsAmg(const SystemsAmg&) = delete;
  SystemsAmg& operator=(const SystemsAmg&) = delete;

  // Whether hypre is built in and can run here (why not in *why).
  static bool available(std::string* why = nullptr);

  // A new hierarchy for lower + shift I (lower: the lower triangle of a symmetric positive
  // definite matrix, as the optimizer assembles it); function[i] in 0..2: the coordinate
  // of unknown i. Replaces the last one; on failure none is ready. The full rows go to
  // hypre in runs of about chunkEntries entries (0: a sixteenth of the matrix, at least
  // 2^20), so that no full copy of the matrix is made.
  Status setup(const Eigen::SparseMatrix<double>& lower, double shift, const std::vector<int>& function,
    int64_t chunkEntries = 0);
  bool ready() const;
  int rows() const;

  // z = one V-cycle of the hierarchy on r from zero: a fixed symmetric positive definite
  // approximation of the set-up matrix's inverse, so it may precondition CG on a later
  // system of the same pattern.
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
}
