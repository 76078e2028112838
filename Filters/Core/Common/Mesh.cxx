#include "Mesh.h"

namespace ht
{
const char* patchName(int patch)
{
  static const char* const names[PatchCount] = { "front", "back", "left", "right", "top",
    "bottom" };
  return (patch >= 0 && patch < PatchCount) ? names[patch] : "invalid";
}
}
