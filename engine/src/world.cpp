#include "rbfnav/world.hpp"

#include <stdexcept>

#include "rbfnav/rng.hpp"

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

}  // namespace rbfnav
