#include "rbfnav/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rbfnav/base/rng.hpp"

namespace rbfnav {

Vec2 World::sample_free(Rng& rng, double min_clearance, Vec2 avoid, double min_distance,
                        int max_tries) const {
  const Box b = bounds();
  for (int i = 0; i < max_tries; ++i) {
    const Vec2 p{rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y)};
    if (blocked(p) || distance(p, avoid) < min_distance || !same_component(p, avoid)) continue;
    if (clearance(p) < min_clearance) continue;
    return p;
  }
  throw std::runtime_error("no free start point found after " + std::to_string(max_tries) +
                           " draws (clearance >= " + std::to_string(min_clearance) +
                           ", distance to target >= " + std::to_string(min_distance) +
                           ", joined to the target by free space)");
}

double World::ray_length(Vec2 from, Vec2 dir, double max) const {
  if (!(max > 0.0) || blocked(from)) return 0.0;
  if (segment_free(from, from + max * dir)) return max;
  // segment_free(from, from + lo dir) holds, from + hi dir does not.
  double lo = 0.0, hi = max;
  const double tolerance = 1e-9 * max;
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    (segment_free(from, from + mid * dir) ? lo : hi) = mid;
  }
  return lo;
}

void World::ray_lengths(Vec2 from, std::span<const Vec2> dirs, double max, std::span<double> out) const {
  for (std::size_t k = 0; k < dirs.size(); ++k) out[k] = ray_length(from, dirs[k], max);
}

}  // namespace rbfnav
