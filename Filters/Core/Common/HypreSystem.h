// One hypre linear system on one process: the IJ matrix of a matrix in compressed rows and
// two IJ vectors (the right-hand side b and the solution x), destroyed with the object.
// Shared by the Dirichlet solves (HarmonicSolve.h) and the map optimizer's systems AMG
// (SystemsAmg.h). Only with hypre (HT_HAVE_HYPRE); hold HypreRuntime's mutex around every
// call, the destructor's included.
#pragma once

#ifdef HT_HAVE_HYPRE
#define OMPI_SKIP_MPICXX 1 // MPI's C interface only: no MPI C++ library to link
#define MPICH_SKIP_MPICXX 1
#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>

#include <vector>

namespace ht
{
class HypreSystem
{
public:
  HypreSystem() = default;
  ~HypreSystem() { this->release(); }
  HypreSystem(const HypreSystem&) = delete;
  HypreSystem& operator=(const HypreSystem&) = delete;

  // rows: n; rowSizes: each row's entry count; columns and values: the rows' entries one
  // after another (the whole matrix, not a triangle); b0, x0: the vectors' first values
  // (nullptr: zeros). Any earlier system is released first. False when hypre reports an
  // error (the system is then released).
  bool assemble(HYPRE_Int rows, const HYPRE_Int* rowSizes, const HYPRE_BigInt* columns, const double* values,
    const double* b0 = nullptr, const double* x0 = nullptr);
  // The same in pieces, so that the caller needs no copy of the whole matrix: create with
  // every row's size, then setRows for consecutive runs of rows (count rows from first,
  // their entries one after another), then finish (the vectors). False as above.
  bool create(HYPRE_Int rows, const HYPRE_Int* rowSizes);
  void setRows(HYPRE_Int first, HYPRE_Int count, const HYPRE_Int* rowSizes, const HYPRE_BigInt* columns,
    const double* values);
  bool finish(const double* b0 = nullptr, const double* x0 = nullptr);
  void release();

  HYPRE_Int rows() const { return HYPRE_Int(this->Indices.size()); }
  HYPRE_ParCSRMatrix matrix() const { return this->A; }
  HYPRE_ParVector rhs() const { return this->B; }
  HYPRE_ParVector solution() const { return this->X; }
  // b = values, x = 0 (a preconditioner's application), then x read back.
  void setRhs(const double* values, bool zeroSolution);
  void getSolution(double* values) const;

private:
  HYPRE_IJMatrix IJMatrix = nullptr;
  HYPRE_IJVector IJRhs = nullptr, IJSolution = nullptr;
  HYPRE_ParCSRMatrix A = nullptr;
  HYPRE_ParVector B = nullptr, X = nullptr;
  std::vector<HYPRE_BigInt> Indices;
  std::vector<double> Zeros;
};
}
#endif
