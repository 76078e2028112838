// The promises of the validation + meshing entry point, checked on one OBJ text: shared
// by the libFuzzer target (which aborts on a broken promise) and the corpus test (which
// runs every file of Testing/Fuzz/corpus through it in every build).
#pragma once

#include <string>

namespace ht::fuzz
{
// Parses the text (parseObjText), prepares the surface (prepareSurface) and, when it is
// accepted and small, meshes it (tetrahedralize). Returns "" when every promise held:
// each failure has a one-line message, a refused text's names its line; a parsed
// surface has finite coordinates; an accepted surface is closed, manifold, one
// component, genus 0, outward, free of crossings, and maps back into the input; a mesh has
// tets whose corners are its points. Otherwise returns the broken promise.
// Options come from the text: a line "#largest" keeps the largest component, "#repair"
// repairs self-intersections, "#nomesh" skips TetGen. `outcome` (optional) gets the
// message of the step that failed, or "meshed" / "accepted".
std::string checkPrepareSurface(const std::string& text, std::string* outcome = nullptr);
}
