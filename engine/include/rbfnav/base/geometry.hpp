// 2D points and the small geometric primitives the worlds are built from.
// All lengths are in map units.
#pragma once

#include <algorithm>
#include <cmath>

namespace rbfnav {

/// A point or a vector in the plane.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend bool operator==(Vec2 a, Vec2 b) = default;
};

inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm_sq(Vec2 a) { return dot(a, a); }
inline double norm(Vec2 a) { return std::sqrt(norm_sq(a)); }
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }
/// The unit vector at angle `radians` from the x axis.
inline Vec2 direction(double radians) { return {std::cos(radians), std::sin(radians)}; }

/// floor(x) and ceil(x) as int, for finite x within int's range (cell
/// coordinates): the same values as static_cast<int>(std::floor(x)), by a
/// truncating cast and a compare (std::floor is a call, or a long inline
/// sequence, on x86-64 without SSE4.1).
inline int floor_to_int(double x) {
  const int i = static_cast<int>(x);
  return i - (x < i);
}
inline int ceil_to_int(double x) {
  const int i = static_cast<int>(x);
  return i + (x > i);
}

/// An axis-aligned box [lo.x, hi.x] x [lo.y, hi.y].
struct Box {
  Vec2 lo;
  Vec2 hi;
  double width() const { return hi.x - lo.x; }
  double height() const { return hi.y - lo.y; }
  bool contains(Vec2 p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
  }
};

/// True if p lies in the closed axis-aligned box spanned by a and b (for a
/// p collinear with [a, b]: on the segment).
inline bool in_segment_box(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

/// Distance from p to the closed segment [a, b].
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b);

/// True if the closed segments [a, b] and [c, d] share a point.
bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// Distance between the closed segments [a, b] and [c, d] (0 if they meet).
double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// Distance between the closed segment [a, b] and the closed box (0 if they meet).
double segment_box_distance(Vec2 a, Vec2 b, const Box& box);

/// The smallest t in [0, tmax] with from + t dir in the closed box (the slab
/// method; a component of dir that is exactly 0 runs along its slab),
/// infinity if there is none.
double ray_box_entry(Vec2 from, Vec2 dir, const Box& box, double tmax);

}  // namespace rbfnav
