#include "SystemsAmg.h"

#ifdef HT_HAVE_HYPRE
#include "HypreRuntime.h"
#include "HypreSystem.h"

#include <HYPRE_utilities.h>
#include <_hypre_utilities.h> // hypre_CTAlloc: the dof functions are freed by hypre

#include <cstdlib>
#include <mutex>
#endif

namespace ht
{
#ifdef HT_HAVE_HYPRE
struct SystemsAmg::Impl
{
  HypreSystem system;
  HYPRE_Solver amg = nullptr;

  void release()
  {
    if (amg)
      HYPRE_BoomerAMGDestroy(amg);
    amg = nullptr;
    system.release();
    HYPRE_ClearAllErrors();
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
  return impl_ ? int(impl_->system.rows()) : 0;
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
    if (!h.system.assemble(HYPRE_Int(n), rowSizes.data(), columns, full.valuePtr()))
    {
      h.release();
      return Status::failure("systems AMG: hypre could not assemble the system");
    }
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
  HYPRE_BoomerAMGSetup(h.amg, h.system.matrix(), h.system.rhs(), h.system.solution());
  if (HYPRE_GetError())
  {
    h.release();
    return Status::failure("systems AMG: hypre's BoomerAMG setup failed");
  }
  return Status::success();
}

void SystemsAmg::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
  Impl& h = *impl_;
  std::lock_guard<std::mutex> lock(HypreRuntime::instance().mutex());
  h.system.setRhs(r.data(), true);
  HYPRE_BoomerAMGSolve(h.amg, h.system.matrix(), h.system.rhs(), h.system.solution());
  z.resize(h.system.rows());
  h.system.getSolution(z.data());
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
