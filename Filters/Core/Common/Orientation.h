// The robust orientation predicate that every sign test of the core uses (the map's
// inverted tets, TetGen's output, self-intersections, the flips and the boundary's folds).
#pragma once

namespace ht
{
// Robust sign of the volume of (a,b,c,d), each a pointer to 3 doubles: +1 when
// (b-a).((c-a)x(d-a)) > 0, -1 when < 0, 0 when the four points are coplanar; exact
// (Shewchuk's adaptive predicate, as used inside TetGen). Safe to call from several threads.
int orientation3d(const double* a, const double* b, const double* c, const double* d);
}
