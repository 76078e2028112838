// libFuzzer target for the validation + meshing entry point: OBJ text in, parsed by the
// core's reader, checked and cleaned by prepareSurface and, when accepted and small, meshed
// by TetGen (PrepareSurfaceCheck.h). Besides crashes, hangs and sanitizer reports, a broken
// promise of the interface aborts.
#include "PrepareSurfaceCheck.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string broken =
    ht::fuzz::checkPrepareSurface(std::string(reinterpret_cast<const char*>(data), size));
  if (!broken.empty())
  {
    std::fprintf(stderr, "broken promise: %s\n", broken.c_str());
    std::abort();
  }
  return 0;
}
