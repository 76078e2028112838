#include "BlasThreads.h"

#include <dlfcn.h>

namespace ht
{
namespace
{
using GetThreads = int (*)();
using SetThreads = void (*)(int);

// OpenBLAS's entry points when it is the BLAS in the process, else null.
GetThreads getter()
{
  static const GetThreads function =
    reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  return function;
}

SetThreads setter()
{
  static const SetThreads function =
    reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  return function;
}
}

ScopedBlasThreads::ScopedBlasThreads(int threads)
{
  if (!getter() || !setter() || threads < 1)
    return;
  previous_ = getter()();
  if (previous_ != threads)
    setter()(threads);
  else
    previous_ = 0;
}

ScopedBlasThreads::~ScopedBlasThreads()
{
  if (previous_ > 0)
    setter()(previous_);
}
}
