#include "HypreSystem.h"

#ifdef HT_HAVE_HYPRE
#include <HYPRE_utilities.h>
#include <mpi.h>

#include <tuple>

namespace ht
{
bool HypreSystem::assemble(HYPRE_Int rows, const HYPRE_Int* rowSizes, const HYPRE_BigInt* columns,
  const double* values, const double* b0, const double* x0)
{
  if (!this->create(rows, rowSizes))
    return false;
  this->setRows(0, rows, rowSizes, columns, values);
  return this->finish(b0, x0);
}

bool HypreSystem::create(HYPRE_Int rows, const HYPRE_Int* rowSizes)
{
  this->release();
  const MPI_Comm comm = MPI_COMM_SELF;
  const HYPRE_BigInt last = HYPRE_BigInt(rows) - 1;
  this->Indices.resize(size_t(rows));
  for (HYPRE_Int i = 0; i < rows; ++i)
    this->Indices[size_t(i)] = HYPRE_BigInt(i);
  HYPRE_IJMatrixCreate(comm, 0, last, 0, last, &this->IJMatrix);
  HYPRE_IJMatrixSetObjectType(this->IJMatrix, HYPRE_PARCSR);
  // Every row's size given: hypre writes the entries straight into its compressed rows.
  const std::vector<HYPRE_Int> noOffProcessEntries(size_t(rows), 0);
  HYPRE_IJMatrixSetDiagOffdSizes(this->IJMatrix, rowSizes, noOffProcessEntries.data());
  HYPRE_IJMatrixInitialize(this->IJMatrix);
  if (HYPRE_GetError())
  {
    this->release();
    return false;
  }
  return true;
}

void HypreSystem::setRows(HYPRE_Int first, HYPRE_Int count, const HYPRE_Int* rowSizes,
  const HYPRE_BigInt* columns, const double* values)
{
  // hypre's SetValues takes the row counts as non-const; it does not change them.
  HYPRE_IJMatrixSetValues(this->IJMatrix, count, const_cast<HYPRE_Int*>(rowSizes),
    this->Indices.data() + first, columns, values);
}

bool HypreSystem::finish(const double* b0, const double* x0)
{
  const MPI_Comm comm = MPI_COMM_SELF;
  const HYPRE_Int rows = this->rows();
  const HYPRE_BigInt last = HYPRE_BigInt(rows) - 1;
  HYPRE_IJMatrixAssemble(this->IJMatrix);
  HYPRE_IJMatrixGetObject(this->IJMatrix, reinterpret_cast<void**>(&this->A));
  this->Zeros.assign(size_t(rows), 0.0);
  for (auto [vector, values, object] : { std::tuple(&this->IJRhs, b0, &this->B),
         std::tuple(&this->IJSolution, x0, &this->X) })
  {
    HYPRE_IJVectorCreate(comm, 0, last, vector);
    HYPRE_IJVectorSetObjectType(*vector, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(*vector);
    HYPRE_IJVectorSetValues(*vector, rows, this->Indices.data(), values ? values : this->Zeros.data());
    HYPRE_IJVectorAssemble(*vector);
    HYPRE_IJVectorGetObject(*vector, reinterpret_cast<void**>(object));
  }
  if (HYPRE_GetError())
  {
    this->release();
    return false;
  }
  return true;
}

void HypreSystem::release()
{
  if (this->IJSolution)
    HYPRE_IJVectorDestroy(this->IJSolution);
  if (this->IJRhs)
    HYPRE_IJVectorDestroy(this->IJRhs);
  if (this->IJMatrix)
    HYPRE_IJMatrixDestroy(this->IJMatrix);
  this->IJSolution = this->IJRhs = nullptr;
  this->IJMatrix = nullptr;
  this->A = nullptr;
  this->B = this->X = nullptr;
  this->Indices.clear();
  this->Indices.shrink_to_fit();
  this->Zeros.clear();
  this->Zeros.shrink_to_fit();
}

void HypreSystem::setRhs(const double* values, bool zeroSolution)
{
  HYPRE_IJVectorSetValues(this->IJRhs, this->rows(), this->Indices.data(), values);
  if (zeroSolution)
    HYPRE_IJVectorSetValues(this->IJSolution, this->rows(), this->Indices.data(), this->Zeros.data());
}

void HypreSystem::getSolution(double* values) const
{
  HYPRE_IJVectorGetValues(this->IJSolution, this->rows(), this->Indices.data(), values);
}
}
#endif
