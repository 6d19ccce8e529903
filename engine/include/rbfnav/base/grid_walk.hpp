// The cells of a square grid that a segment runs through, in order
// (Amanatides and Woo 1987). Cell (i, j) is the square of side `spacing`
// centred on origin + spacing * (i, j). Used wherever a sensor ray is laid
// on a grid: the graph planner's occupancy map, the D* Lite baseline's.
#pragma once

#include <cmath>
#include <cstdlib>
#include <limits>

#include "rbfnav/base/geometry.hpp"

namespace rbfnav {

/// Calls f(i, j) for every cell [a, b] runs through, from a's to b's (cells
/// off any grid's extent too: the caller bounds them). A segment through a
/// cell corner visits one of the two side cells.
template <class F>
void for_each_cell_on_segment(Vec2 origin, double spacing, Vec2 a, Vec2 b, F&& f) {
  const double u0 = (a.x - origin.x) / spacing + 0.5, v0 = (a.y - origin.y) / spacing + 0.5;
  const double u1 = (b.x - origin.x) / spacing + 0.5, v1 = (b.y - origin.y) / spacing + 0.5;
  int i = floor_to_int(u0), j = floor_to_int(v0);
  const int i_end = floor_to_int(u1), j_end = floor_to_int(v1);
  const double du = u1 - u0, dv = v1 - v0;
  const int si = du > 0 ? 1 : -1, sj = dv > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double step_u = du != 0.0 ? 1.0 / std::abs(du) : kInf, step_v = dv != 0.0 ? 1.0 / std::abs(dv) : kInf;
  double next_u = du > 0 ? (i + 1 - u0) * step_u : du < 0 ? (u0 - i) * step_u : kInf;
  double next_v = dv > 0 ? (j + 1 - v0) * step_v : dv < 0 ? (v0 - j) * step_v : kInf;
  const int cells = std::abs(i_end - i) + std::abs(j_end - j) + 1;
  for (int n = 0; n < cells; ++n) {
    f(i, j);
    if (next_u < next_v) {
      i += si;
      next_u += step_u;
    } else {
      j += sj;
      next_v += step_v;
    }
  }
}

}  // namespace rbfnav
