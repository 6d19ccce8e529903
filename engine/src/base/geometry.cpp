#include "rbfnav/base/geometry.hpp"

#include <algorithm>
#include <limits>

namespace rbfnav {

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len_sq = norm_sq(ab);
  double t = len_sq > 0.0 ? dot(p - a, ab) / len_sq : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return distance(p, a + t * ab);
}

namespace {
// Sign of the orientation of (a, b, c): > 0 counter-clockwise.
int orientation(Vec2 a, Vec2 b, Vec2 c) {
  const double v = cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}
}  // namespace

bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = orientation(a, b, c);
  const int o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a);
  const int o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && in_segment_box(a, b, c)) return true;
  if (o2 == 0 && in_segment_box(a, b, d)) return true;
  if (o3 == 0 && in_segment_box(c, d, a)) return true;
  if (o4 == 0 && in_segment_box(c, d, b)) return true;
  return false;
}

double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (segments_intersect(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

double segment_box_distance(Vec2 a, Vec2 b, const Box& box) {
  if (box.contains(a) || box.contains(b)) return 0.0;
  const Vec2 c[4] = {box.lo, {box.hi.x, box.lo.y}, box.hi, {box.lo.x, box.hi.y}};
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) d = std::min(d, segment_segment_distance(a, b, c[i], c[(i + 1) % 4]));
  return d;
}

double ray_box_entry(Vec2 from, Vec2 dir, const Box& box, double tmax) {
  double t0 = 0.0, t1 = tmax;
  auto slab = [&](double a, double d, double lo, double hi) {
    if (d == 0.0) {
      if (a < lo || a > hi) t1 = -1.0;
      return;
    }
    double s0 = (lo - a) / d, s1 = (hi - a) / d;
    if (s0 > s1) std::swap(s0, s1);
    t0 = std::max(t0, s0);
    t1 = std::min(t1, s1);
  };
  slab(from.x, dir.x, box.lo.x, box.hi.x);
  slab(from.y, dir.y, box.lo.y, box.hi.y);
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

}  // namespace rbfnav
