#include "HypreRuntime.h"

#ifdef HT_HAVE_HYPRE
#define OMPI_SKIP_MPICXX 1 // MPI's C interface only: no MPI C++ library to link
#define MPICH_SKIP_MPICXX 1
#include <HYPRE.h>
#include <HYPRE_utilities.h>
#include <mpi.h>

#include <cstdlib>

namespace ht
{
namespace
{
// A process started without a launcher becomes an Open MPI singleton. By default it
// probes every transport (UCX, shared memory, TCP) and starts a daemon, 0.5-0.9 s
// measured here; a one-process world needs none of it (0.15 s). Only defaults are set:
// the user's environment wins, and launched jobs are left alone.
void preferLightweightSingleton()
{
#ifdef OPEN_MPI
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK"))
    return;
  setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
  setenv("OMPI_MCA_pml", "ob1", 0);
  setenv("OMPI_MCA_btl", "self", 0);
#endif
}
}

HypreRuntime& HypreRuntime::instance()
{
  static HypreRuntime runtime;
  return runtime;
}

HypreRuntime::HypreRuntime()
{
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (finalized)
  {
    this->Error = "MPI was already finalized; hypre cannot run";
    return;
  }
  if (!initialized)
  {
    preferLightweightSingleton();
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
    {
      this->Error = "MPI_Init_thread failed; hypre cannot run";
      return;
    }
    this->StartedMpi = true;
  }
  HYPRE_Init();
}

HypreRuntime::~HypreRuntime()
{
  if (!this->Error.empty())
    return;
  HYPRE_Finalize();
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (this->StartedMpi && !finalized)
    MPI_Finalize();
}
}
#endif
