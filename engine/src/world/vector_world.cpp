#include "rbfnav/world/vector_world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

namespace rbfnav {

namespace {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;  // (clang 14 deduces no aggregate's arguments)

// Even-odd rule; points on an edge count as inside.
bool polygon_contains(const std::vector<Vec2>& v, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    // On the edge: only where p lies in the edge's box (a cheap test first).
    if (in_segment_box(v[j], v[i], p) && point_segment_distance(p, v[j], v[i]) == 0.0) return true;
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

// The smallest t >= 0 where from + t dir (dir a unit vector) touches the
// obstacle (closed), infinity if it never does. from is outside it.
double ray_entry(const Obstacle& o, Vec2 from, Vec2 dir) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  return std::visit(
      Overloaded{
          [&](const RectObstacle& r) { return ray_box_entry(from, dir, r.box, kNever); },
          [&](const CircleObstacle& c) {
            const Vec2 f = from - c.centre;
            const double b = dot(f, dir), disc = b * b - (norm_sq(f) - c.radius * c.radius);
            if (disc < 0.0) return kNever;
            const double t = -b - std::sqrt(disc);
            return t >= 0.0 ? t : kNever;
          },
          [&](const PolygonObstacle& g) {
            double best = kNever;
            const auto& v = g.vertices;
            for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
              const Vec2 e = v[i] - v[j], w = v[j] - from;
              const double den = cross(dir, e);
              if (den == 0.0) {  // parallel: a hit only if on the ray's line, at the nearer end
                if (cross(w, dir) != 0.0) continue;
                for (const Vec2 q : {v[j], v[i]})
                  if (const double t = dot(q - from, dir); t >= 0.0) best = std::min(best, t);
                continue;
              }
              const double t = cross(w, e) / den, s = cross(w, dir) / den;
              if (t >= 0.0 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
            }
            return best;
          },
      },
      o);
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

double VectorWorld::ray_length(Vec2 from, Vec2 dir, double max) const {
  if (!(max > 0.0) || blocked(from)) return 0.0;
  // Where the ray leaves the bounds, then the first obstacle it touches
  // before that, among those whose box the ray's span meets.
  double out = std::numeric_limits<double>::infinity();
  if (dir.x != 0.0) out = std::min(out, ((dir.x > 0.0 ? bounds_.hi.x : bounds_.lo.x) - from.x) / dir.x);
  if (dir.y != 0.0) out = std::min(out, ((dir.y > 0.0 ? bounds_.hi.y : bounds_.lo.y) - from.y) / dir.y);
  const double reach = std::min(max, out);
  const Vec2 end = from + reach * dir;
  const Box span{{std::min(from.x, end.x), std::min(from.y, end.y)}, {std::max(from.x, end.x), std::max(from.y, end.y)}};
  double hit = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < obstacles_.size(); ++i)
    if (!boxes_apart(span, boxes_[i])) hit = std::min(hit, ray_entry(obstacles_[i], from, dir));
  // segment_free holds up to the bounds' edge, and not at an obstacle's
  // touching point: stop just short of that.
  const double length = hit > reach ? reach : std::max(0.0, hit - 1e-12 * max);
  // A ray that grazes an edge (along it, or through a vertex, to within
  // rounding) may be judged otherwise by segment_free, which rounds the
  // segment's end: checked, and then bisected as World does.
  if (segment_free(from, from + length * dir) &&
      (length == reach || !segment_free(from, from + std::min(reach, length + 2e-9 * max) * dir)))
    return length;
  return World::ray_length(from, dir, max);
}

double VectorWorld::clearance(Vec2 p) const {
  if (!bounds_.contains(p)) return 0.0;
  double d = std::min({p.x - bounds_.lo.x, bounds_.hi.x - p.x, p.y - bounds_.lo.y,
                       bounds_.hi.y - p.y});
  for (std::size_t i = 0; i < obstacles_.size(); ++i)
    if (box_distance(boxes_[i], p) < d) d = std::min(d, obstacle_distance(obstacles_[i], p));
  return d;
}

double VectorWorld::segment_clearance(Vec2 a, Vec2 b, double below) const {
  if (!segment_free(a, b)) return 0.0;
  // The bounds: inside a box the distance to its sides is concave, so its
  // minimum along the segment is at an end.
  auto to_bounds = [&](Vec2 p) {
    return std::min({p.x - bounds_.lo.x, bounds_.hi.x - p.x, p.y - bounds_.lo.y, bounds_.hi.y - p.y});
  };
  double best = std::min({below, to_bounds(a), to_bounds(b)});
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    if (segment_box_distance(a, b, boxes_[i]) >= best) continue;  // its box is farther: so is it
    const double d = std::visit(
        Overloaded{
            [&](const RectObstacle& r) { return segment_box_distance(a, b, r.box); },
            [&](const CircleObstacle& c) { return std::max(0.0, point_segment_distance(c.centre, a, b) - c.radius); },
            [&](const PolygonObstacle& g) {
              double e = std::numeric_limits<double>::infinity();
              const auto& v = g.vertices;
              for (std::size_t k = 0, j = v.size() - 1; k < v.size(); j = k++)
                e = std::min(e, segment_segment_distance(a, b, v[j], v[k]));
              return e;  // (the segment is free: outside the polygon)
            },
        },
        obstacles_[i]);
    best = std::min(best, d);
  }
  return best;
}

const VectorWorld::Regions& VectorWorld::regions() const {
  std::call_once(regions_once_, [this] {
    auto r = std::make_unique<Regions>();
    r->spacing = std::max(bounds_.width(), bounds_.height()) / 400.0;
    r->nx = std::max(1, static_cast<int>(std::ceil(bounds_.width() / r->spacing - 1e-9)));
    r->ny = std::max(1, static_cast<int>(std::ceil(bounds_.height() / r->spacing - 1e-9)));
    r->origin = {bounds_.lo.x + 0.5 * r->spacing, bounds_.lo.y + 0.5 * r->spacing};
    const int nx = r->nx, ny = r->ny;
    auto node = [&](int i, int j) { return Vec2{r->origin.x + i * r->spacing, r->origin.y + j * r->spacing}; };
    std::vector<std::int32_t>& label = r->label;
    label.assign(static_cast<std::size_t>(nx) * ny, -2);  // -2: free, not labelled yet
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (blocked(node(i, j))) label[static_cast<std::size_t>(j) * nx + i] = -1;
    std::vector<int> stack;
    std::int32_t next = 0;
    for (int start = 0; start < nx * ny; ++start) {
      if (label[static_cast<std::size_t>(start)] != -2) continue;
      label[static_cast<std::size_t>(start)] = next;
      stack.push_back(start);
      while (!stack.empty()) {
        const int k = stack.back();
        stack.pop_back();
        const int i = k % nx, j = k / nx;
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int a = i + di, b = j + dj;
            if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx || b >= ny) continue;
            const std::size_t kk = static_cast<std::size_t>(b) * nx + a;
            if (label[kk] != -2 || !segment_free(node(i, j), node(a, b))) continue;
            label[kk] = next;
            stack.push_back(static_cast<int>(kk));
          }
      }
      ++next;
    }
    regions_ = std::move(r);
  });
  return *regions_;
}

std::int32_t VectorWorld::region_of(Vec2 p) const {
  if (blocked(p)) return -1;
  const Regions& r = regions();
  const int i0 = static_cast<int>(std::floor((p.x - r.origin.x) / r.spacing));
  const int j0 = static_cast<int>(std::floor((p.y - r.origin.y) / r.spacing));
  // The nodes of p's raster cell first, then the ring around it.
  for (int ring = 1; ring <= 2; ++ring)
    for (int j = j0 - ring + 1; j <= j0 + ring; ++j)
      for (int i = i0 - ring + 1; i <= i0 + ring; ++i) {
        if (i < 0 || j < 0 || i >= r.nx || j >= r.ny) continue;
        const std::int32_t l = r.label[static_cast<std::size_t>(j) * r.nx + i];
        if (l >= 0 && segment_free(p, {r.origin.x + i * r.spacing, r.origin.y + j * r.spacing})) return l;
      }
  return -1;
}

bool VectorWorld::same_component(Vec2 a, Vec2 b) const {
  const std::int32_t ra = region_of(a);
  return ra >= 0 && ra == region_of(b);
}

}  // namespace rbfnav
