#include "rbfnav/vector_world.hpp"

#include <algorithm>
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

std::vector<Vec2> box_corners(const Box& b) {
  return {b.lo, {b.hi.x, b.lo.y}, b.hi, {b.lo.x, b.hi.y}};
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
          [&](const RectObstacle& r) {
            const double dx = std::max({r.box.lo.x - p.x, 0.0, p.x - r.box.hi.x});
            const double dy = std::max({r.box.lo.y - p.y, 0.0, p.y - r.box.hi.y});
            return std::sqrt(dx * dx + dy * dy);
          },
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

VectorWorld::VectorWorld(Box bounds, std::vector<Obstacle> obstacles)
    : bounds_(bounds), obstacles_(std::move(obstacles)) {}

bool VectorWorld::blocked(Vec2 p) const {
  if (!bounds_.contains(p)) return true;
  return std::any_of(obstacles_.begin(), obstacles_.end(),
                     [&](const Obstacle& o) { return obstacle_contains(o, p); });
}

bool VectorWorld::segment_free(Vec2 a, Vec2 b) const {
  // The bounds are convex: both ends inside means the whole segment is.
  if (!bounds_.contains(a) || !bounds_.contains(b)) return false;
  return std::none_of(obstacles_.begin(), obstacles_.end(),
                      [&](const Obstacle& o) { return obstacle_meets_segment(o, a, b); });
}

double VectorWorld::clearance(Vec2 p) const {
  if (!bounds_.contains(p)) return 0.0;
  double d = std::min({p.x - bounds_.lo.x, bounds_.hi.x - p.x, p.y - bounds_.lo.y,
                       bounds_.hi.y - p.y});
  for (const Obstacle& o : obstacles_) d = std::min(d, obstacle_distance(o, p));
  return d;
}

}  // namespace rbfnav
