// Maps for the benchmarks: square open rooms of a given neuron count, with a
// few obstacles scaled to the room, so that every size has the same shape.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include <vector>

#include "rbfnav/base/rng.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav::bench {

/// A room of side s = (round(sqrt(neurons)) - 1) * spacing map units (so a
/// lattice of that spacing has about `neurons` centres), target at
/// (0.85 s, 0.5 s); with obstacles, a wall and two discs between most
/// starts and the target.
inline MapSpec room_map(long neurons, double spacing, bool obstacles = true) {
  const double s = (std::round(std::sqrt(static_cast<double>(neurons))) - 1.0) * spacing;
  std::ostringstream text;
  text << "name room" << neurons << "\nbounds 0 0 " << s << ' ' << s << "\ntarget " << 0.85 * s << ' '
       << 0.5 * s << "\n";
  if (obstacles)
    text << "rect " << 0.6 * s << ' ' << 0.25 * s << ' ' << 0.65 * s << ' ' << 0.75 * s << "\ncircle "
         << 0.3 * s << ' ' << 0.3 * s << ' ' << 0.08 * s << "\ncircle " << 0.3 * s << ' ' << 0.7 * s << ' '
         << 0.08 * s << "\n";
  return parse_text_map(text.str(), "room" + std::to_string(neurons));
}

/// Points drawn uniformly in the map's bounds.
inline std::vector<Vec2> random_points(const MapSpec& map, int count, Rng& rng) {
  const Box b = map.world->bounds();
  std::vector<Vec2> points;
  for (int i = 0; i < count; ++i) points.push_back({rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y)});
  return points;
}

/// A robot-like walk: steps of length `step`, heading within 0.5 rad of +x,
/// from (0.1, 0.5) of the room, back there whenever a step would be blocked.
inline std::vector<Vec2> robot_walk(const MapSpec& map, double step, int count, Rng& rng) {
  const Box b = map.world->bounds();
  const Vec2 home{0.1 * b.width(), 0.5 * b.height()};
  std::vector<Vec2> walk;
  Vec2 p = home;
  for (int i = 0; i < count; ++i) {
    const Vec2 q = p + step * direction(rng.uniform(-0.5, 0.5));
    p = b.contains(q) && !map.world->blocked(q) ? q : home;
    walk.push_back(p);
  }
  return walk;
}

}  // namespace rbfnav::bench
