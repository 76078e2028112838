// What a mesh file holds that its VTK reader would take without a word: scans of the
// bytes of STL, PLY and legacy VTK files (OBJ: parseObjText in ObjText.h), run before the
// reader. VTK's readers turn a token that is not a number into 0 (vtkPLYReader), read
// "nan", "inf" and 1e999 as coordinates, and index past the points they have. Each scan
// fails with one line naming the line (text) or the element (binary) and the defect.
// Without VTK, so that the rules are unit-tested and fuzzed like the rest of the core.
#pragma once

#include "Status.h"

#include <string>
#include <string_view>

namespace ht
{
// The next whitespace-separated token of line from pos, pos advanced past it (empty at the
// end): the scans' and parseObjText's one tokenizer.
std::string_view nextToken(std::string_view line, size_t& pos);

// A coordinate token of a text mesh file as a finite double. Returns "" or the defect:
// "'abc' is not a number", "'1e999' overflows a double", "'nan' is not a finite number".
// A leading '+' is taken; an underflow (1e-999) reads as 0.
std::string parseFiniteNumber(std::string_view token, double& value);

// An STL file, ASCII or binary (binary when its size is 84 + 50 n bytes for the n its
// header announces). ASCII: each "vertex" line has three finite numbers within float
// range (vtkSTLReader stores floats), and each facet at least three vertices. Binary:
// the file holds the triangles its header announces and their corners are finite.
Status scanStl(const std::string& bytes);

// A PLY file, ASCII or binary (either endianness), as its header declares it: every
// value is a number of its property's type, the vertices' x, y, z are finite, each face
// of the "vertex_indices" (or "vertex_index") list has at least three corners, each one
// of the declared vertices, and the data holds every element the header declares.
Status scanPly(const std::string& bytes);

// A legacy VTK file: in an ASCII one, the numbers of its POINTS section are finite (and
// within float range for float points). Binary ones and the cells are left to the
// reader and to the check of what it read.
Status scanLegacyVtk(const std::string& bytes);
}
