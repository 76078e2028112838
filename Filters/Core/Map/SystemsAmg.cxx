#include "SystemsAmg.h"

#ifdef HT_HAVE_HYPRE
#define OMPI_SKIP_MPICXX 1 // MPI's C interface only: no MPI C++ library to link
#define MPICH_SKIP_MPICXX 1
#include "HypreRuntime.h"

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <HYPRE_utilities.h>
#include <_hypre_utilities.h> // hypre_CTAlloc: the dof functions are freed by hypre
#include <mpi.h>

#include <cstdlib>
#include <mutex>
#endif

namespace ht
{
#ifdef HT_HAVE_HYPRE
struct SystemsAmg::Impl
{
  HYPRE_IJMatrix matrix = nullptr;
  HYPRE_IJVector rhs = nullptr, x = nullptr;
  HYPRE_ParCSRMatrix A = nullptr;
  HYPRE_ParVector b = nullptr, y = nullptr;
  HYPRE_Solver amg = nullptr;
  std::vector<HYPRE_BigInt> indices;
  mutable Eigen::VectorXd zeros;

  void release()
  {
    if (amg)
      HYPRE_BoomerAMGDestroy(amg);
    if (x)
      HYPRE_IJVectorDestroy(x);
    if (rhs)
      HYPRE_IJVectorDestroy(rhs);
    if (matrix)
      HYPRE_IJMatrixDestroy(matrix);
    HYPRE_ClearAllErrors();
    amg = nullptr;
    x = rhs = nullptr;
    matrix = nullptr;
    A = nullptr;
    b = y = nullptr;
  }
  ~Impl() { release(); }
};

SystemsAmg::SystemsAmg() = default;

SystemsAmg::~SystemsAmg()
{
  if (impl_)
  {
    std::lock_guard<std::mutex> lock(HypreRuntime::instance().mutex());
    impl_.reset();
  }
}

bool SystemsAmg::available(std::string* why)
{
  const std::string& error = HypreRuntime::instance().error();
  if (why)
    *why = error;
  return error.empty();
}

bool SystemsAmg::ready() const
{
  return impl_ && impl_->amg;
}

int SystemsAmg::rows() const
{
  return impl_ ? int(impl_->indices.size()) : 0;
}

Status SystemsAmg::setup(
  const Eigen::SparseMatrix<double>& lower, double shift, const std::vector<int>& function)
{
  HypreRuntime& runtime = HypreRuntime::instance();
  if (!runtime.error().empty())
    return Status::failure(runtime.error());
  const Eigen::Index n = lower.rows();
  if (lower.cols() != n || Eigen::Index(function.size()) != n || n == 0)
    return Status::failure("systems AMG: the matrix and the unknowns' coordinates disagree");
  for (int f : function)
    if (f < 0 || f > 2)
      return Status::failure("systems AMG: an unknown's coordinate is not 0, 1 or 2");
  std::lock_guard<std::mutex> lock(runtime.mutex());
  if (!impl_)
    impl_ = std::make_unique<Impl>();
  Impl& h = *impl_;
  // The last hierarchy goes first, and the full copy below before the new one is set up:
  // at 300k vertices each is hundreds of MB.
  h.release();
  static_assert(sizeof(HYPRE_Real) == sizeof(double), "hypre must use double precision");
  static_assert(sizeof(HYPRE_Int) == sizeof(int), "hypre's HYPRE_Int must be an int");
  const MPI_Comm comm = MPI_COMM_SELF;
  const HYPRE_BigInt last = HYPRE_BigInt(n - 1);
  h.indices.resize(size_t(n));
  for (Eigen::Index i = 0; i < n; ++i)
    h.indices[size_t(i)] = HYPRE_BigInt(i);
  {
    // Full rows (hypre takes the whole symmetric matrix), the shift on the diagonal.
    Eigen::SparseMatrix<double, Eigen::RowMajor, int> full = lower.selfadjointView<Eigen::Lower>();
    if (shift != 0)
      for (Eigen::Index i = 0; i < n; ++i)
        full.coeffRef(i, i) += shift;
    full.makeCompressed();
    std::vector<HYPRE_Int> rowSizes(static_cast<size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i)
      rowSizes[size_t(i)] = HYPRE_Int(full.outerIndexPtr()[i + 1] - full.outerIndexPtr()[i]);
    // hypre's column indices are Eigen's where HYPRE_BigInt is an int (no copy).
    std::vector<HYPRE_BigInt> columnCopy;
    const HYPRE_BigInt* columns = nullptr;
    if constexpr (sizeof(HYPRE_BigInt) == sizeof(int))
      columns = reinterpret_cast<const HYPRE_BigInt*>(full.innerIndexPtr());
    else
    {
      columnCopy.assign(full.innerIndexPtr(), full.innerIndexPtr() + full.nonZeros());
      columns = columnCopy.data();
    }
    HYPRE_IJMatrixCreate(comm, 0, last, 0, last, &h.matrix);
    HYPRE_IJMatrixSetObjectType(h.matrix, HYPRE_PARCSR);
    const std::vector<HYPRE_Int> noOffProcessEntries(static_cast<size_t>(n), 0);
    HYPRE_IJMatrixSetDiagOffdSizes(h.matrix, rowSizes.data(), noOffProcessEntries.data());
    HYPRE_IJMatrixInitialize(h.matrix);
    HYPRE_IJMatrixSetValues(h.matrix, HYPRE_Int(n), rowSizes.data(), h.indices.data(), columns, full.valuePtr());
    HYPRE_IJMatrixAssemble(h.matrix);
    HYPRE_IJMatrixGetObject(h.matrix, reinterpret_cast<void**>(&h.A));
  }
  h.zeros = Eigen::VectorXd::Zero(n);
  for (auto [vector, object] : { std::pair{ &h.rhs, &h.b }, std::pair{ &h.x, &h.y } })
  {
    HYPRE_IJVectorCreate(comm, 0, last, vector);
    HYPRE_IJVectorSetObjectType(*vector, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(*vector);
    HYPRE_IJVectorSetValues(*vector, HYPRE_Int(n), h.indices.data(), h.zeros.data());
    HYPRE_IJVectorAssemble(*vector);
    HYPRE_IJVectorGetObject(*vector, reinterpret_cast<void**>(object));
  }
  // Settings measured on armadillo's Newton systems (240,770 unknowns; docs/decisions.md
  // section 25, "Session 12"): HMIS coarsening, extended+i interpolation of at most 4
  // entries, strong threshold 0.5 (the usual choice for 3D systems), one level of
  // aggressive coarsening, l1-scaled hybrid symmetric Gauss-Seidel; one V-cycle a call.
  HYPRE_BoomerAMGCreate(&h.amg);
  HYPRE_BoomerAMGSetPrintLevel(h.amg, 0);
  HYPRE_BoomerAMGSetCoarsenType(h.amg, 10);
  HYPRE_BoomerAMGSetInterpType(h.amg, 6);
  HYPRE_BoomerAMGSetPMaxElmts(h.amg, 4);
  HYPRE_BoomerAMGSetStrongThreshold(h.amg, 0.5);
  HYPRE_BoomerAMGSetAggNumLevels(h.amg, 1);
  HYPRE_BoomerAMGSetRelaxType(h.amg, 8);
  HYPRE_BoomerAMGSetMaxIter(h.amg, 1);
  HYPRE_BoomerAMGSetTol(h.amg, 0.0);
  HYPRE_BoomerAMGSetNumFunctions(h.amg, 3);
  // hypre takes ownership of the dof-function array and frees it with its own allocator.
  HYPRE_Int* dofFunction = hypre_CTAlloc(HYPRE_Int, n, HYPRE_MEMORY_HOST);
  for (Eigen::Index i = 0; i < n; ++i)
    dofFunction[i] = HYPRE_Int(function[size_t(i)]);
  HYPRE_BoomerAMGSetDofFunc(h.amg, dofFunction);
  HYPRE_BoomerAMGSetup(h.amg, h.A, h.b, h.y);
  if (HYPRE_GetError())
  {
    h.release();
    return Status::failure("systems AMG: hypre's BoomerAMG setup failed");
  }
  return Status::success();
}

void SystemsAmg::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
  const Impl& h = *impl_;
  const HYPRE_Int n = HYPRE_Int(h.indices.size());
  std::lock_guard<std::mutex> lock(HypreRuntime::instance().mutex());
  HYPRE_IJVectorSetValues(h.rhs, n, h.indices.data(), r.data());
  HYPRE_IJVectorSetValues(h.x, n, h.indices.data(), h.zeros.data());
  HYPRE_BoomerAMGSolve(h.amg, h.A, h.b, h.y);
  z.resize(n);
  HYPRE_IJVectorGetValues(h.x, n, h.indices.data(), z.data());
}
#else
struct SystemsAmg::Impl
{
};
SystemsAmg::SystemsAmg() = default;
SystemsAmg::~SystemsAmg() = default;
bool SystemsAmg::available(std::string* why)
{
  if (why)
    *why = "built without hypre";
  return false;
}
bool SystemsAmg::ready() const
{
  return false;
}
int SystemsAmg::rows() const
{
  return 0;
}
Status SystemsAmg::setup(const Eigen::SparseMatrix<double>&, double, const std::vector<int>&)
{
  return Status::failure("systems AMG: built without hypre");
}
void SystemsAmg::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
  z = r;
}
#endif
}
