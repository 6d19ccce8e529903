#include "rbfnav/vector_world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rbfnav {

namespace {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};

// Even-odd rule; points on an edge count as inside.
bool polygon_contains(const std::vector<Vec2>& v, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if (point_segment_distance(p, v[j], v[i]) == 0.0) return true;
    if ((v[i].y > p.y) != (v[j].y > p.y)) {
      const double x_cross = v[j].x + (p.y - v[j].y) * (v[i].x - v[j].x) / (v[i].y - v[j].y);
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

double polygon_edge_distance(const std::vector<Vec2>& v, Vec2 p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    d = std::min(d, point_segment_distance(p, v[j], v[i]));
  return d;
}

std::array<Vec2, 4> box_corners(const Box& b) {
  return {b.lo, Vec2{b.hi.x, b.lo.y}, b.hi, Vec2{b.lo.x, b.hi.y}};
}

// Distance from p to the box (0 inside): a lower bound on the distance to
// anything inside it.
double box_distance(const Box& b, Vec2 p) {
  const double dx = std::max({b.lo.x - p.x, 0.0, p.x - b.hi.x});
  const double dy = std::max({b.lo.y - p.y, 0.0, p.y - b.hi.y});
  return std::sqrt(dx * dx + dy * dy);
}

// True if the boxes are apart (no common point).
bool boxes_apart(const Box& a, const Box& b) {
  return a.hi.x < b.lo.x || b.hi.x < a.lo.x || a.hi.y < b.lo.y || b.hi.y < a.lo.y;
}

}  // namespace

bool obstacle_contains(const Obstacle& o, Vec2 p) {
  return std::visit(
      Overloaded{
          [&](const RectObstacle& r) { return r.box.contains(p); },
          [&](const CircleObstacle& c) { return norm_sq(p - c.centre) <= c.radius * c.radius; },
          [&](const PolygonObstacle& g) { return polygon_contains(g.vertices, p); },
      },
      o);
}

double obstacle_distance(const Obstacle& o, Vec2 p) {
  return std::visit(
      Overloaded{
          [&](const RectObstacle& r) { return box_distance(r.box, p); },
          [&](const CircleObstacle& c) { return std::max(0.0, distance(p, c.centre) - c.radius); },
          [&](const PolygonObstacle& g) {
            return polygon_contains(g.vertices, p) ? 0.0 : polygon_edge_distance(g.vertices, p);
          },
      },
      o);
}

bool obstacle_meets_segment(const Obstacle& o, Vec2 a, Vec2 b) {
  return std::visit(
      Overloaded{
          [&](const RectObstacle& r) {
            if (r.box.contains(a) || r.box.contains(b)) return true;
            const auto c = box_corners(r.box);
            for (int i = 0; i < 4; ++i)
              if (segments_intersect(a, b, c[i], c[(i + 1) % 4])) return true;
            return false;
          },
          [&](const CircleObstacle& c) { return point_segment_distance(c.centre, a, b) <= c.radius; },
          [&](const PolygonObstacle& g) {
            if (polygon_contains(g.vertices, a)) return true;
            const auto& v = g.vertices;
            for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
              if (segments_intersect(a, b, v[j], v[i])) return true;
            return false;
          },
      },
      o);
}

Box obstacle_bounding_box(const Obstacle& o) {
  return std::visit(
      Overloaded{
          [](const RectObstacle& r) { return r.box; },
          [](const CircleObstacle& c) {
            return Box{c.centre - Vec2{c.radius, c.radius}, c.centre + Vec2{c.radius, c.radius}};
          },
          [](const PolygonObstacle& g) {
            Box b{g.vertices.front(), g.vertices.front()};
            for (const Vec2& v : g.vertices) {
              b.lo = {std::min(b.lo.x, v.x), std::min(b.lo.y, v.y)};
              b.hi = {std::max(b.hi.x, v.x), std::max(b.hi.y, v.y)};
            }
            return b;
          },
      },
      o);
}

VectorWorld::VectorWorld(Box bounds, std::vector<Obstacle> obstacles)
    : bounds_(bounds), obstacles_(std::move(obstacles)) {
  boxes_.reserve(obstacles_.size());
  // Padded, so that rounding at a box's edge never culls a touching query.
  const Vec2 pad{1e-9, 1e-9};
  for (const Obstacle& o : obstacles_) {
    const Box b = obstacle_bounding_box(o);
    boxes_.push_back({b.lo - pad, b.hi + pad});
  }
}

bool VectorWorld::blocked(Vec2 p) const {
  if (!bounds_.contains(p)) return true;
  for (std::size_t i = 0; i < obstacles_.size(); ++i)
    if (boxes_[i].contains(p) && obstacle_contains(obstacles_[i], p)) return true;
  return false;
}

bool VectorWorld::segment_free(Vec2 a, Vec2 b) const {
  // The bounds are convex: both ends inside means the whole segment is.
  if (!bounds_.contains(a) || !bounds_.contains(b)) return false;
  const Box span{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
  for (std::size_t i = 0; i < obstacles_.size(); ++i)
    if (!boxes_apart(span, boxes_[i]) && obstacle_meets_segment(obstacles_[i], a, b)) return false;
  return true;
}

double VectorWorld::clearance(Vec2 p) const {
  if (!bounds_.contains(p)) return 0.0;
  double d = std::min({p.x - bounds_.lo.x, bounds_.hi.x - p.x, p.y - bounds_.lo.y,
                       bounds_.hi.y - p.y});
  for (std::size_t i = 0; i < obstacles_.size(); ++i)
    if (box_distance(boxes_[i], p) < d) d = std::min(d, obstacle_distance(obstacles_[i], p));
  return d;
}

}  // namespace rbfnav
