// The fuzzer's OBJ-aware mutation: one number of the text (a coordinate or a face index)
// replaced by what readers take silently or mishandle: nan, inf, 1e999, a token that is
// no number, 0 or an index out of range. Byte-level mutations rarely write "nan" into a
// coordinate; this reaches the number checks of parseObjText at once.
#pragma once

#include <string>

namespace ht::fuzz
{
// Replaces one numeric token of `text`, both chosen from `seed` (the same seed, the same
// result: the CI run stays reproducible). False, text unchanged, when it has no number.
bool mutateObjToken(std::string& text, unsigned seed);
}
