// libFuzzer target for the validation + meshing entry point: OBJ text in, parsed by the
// core's reader, checked and cleaned by prepareSurface and, when accepted and small, meshed
// by TetGen (PrepareSurfaceCheck.h). Besides crashes, hangs and sanitizer reports, a broken
// promise of the interface aborts. Half of the mutations replace one number of the text
// (ObjTokenMutator.h), the other half are libFuzzer's own; both draw from libFuzzer's
// seed (-seed), so a run from a fixed seed is the same every time.
#include "ObjTokenMutator.h"
#include "PrepareSurfaceCheck.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t maxSize);

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t maxSize, unsigned int seed)
{
  if (seed % 2 == 0)
  {
    std::string text(reinterpret_cast<const char*>(data), size);
    if (ht::fuzz::mutateObjToken(text, seed / 2) && text.size() <= maxSize)
    {
      std::memcpy(data, text.data(), text.size());
      return text.size();
    }
  }
  return LLVMFuzzerMutate(data, size, maxSize);
}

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
