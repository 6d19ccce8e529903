#include "rbfnav/scoring/potential_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rbfnav/base/rng.hpp"

namespace rbfnav {

Vec2 potential_field_force(const MapSpec& map, const PotentialFieldOptions& o, Vec2 p) {
  const Vec2 to_target = map.target - p;
  const double dist = norm(to_target);
  Vec2 f = dist > 0 ? (o.attractive_gain / dist) * to_target : Vec2{};
  const World& w = *map.world;
  if (o.repulsive_gain <= 0 || w.clearance_lower_bound(p) >= o.influence_distance) return f;
  const double d = w.clearance(p);
  if (d > 0 && d < o.influence_distance && o.repulsive_gain > 0) {
    const double h = std::min(0.01, 0.25 * d);
    const Vec2 grad{(w.clearance({p.x + h, p.y}) - w.clearance({p.x - h, p.y})) / (2 * h),
                    (w.clearance({p.x, p.y + h}) - w.clearance({p.x, p.y - h})) / (2 * h)};
    const double push = o.repulsive_gain * (1.0 / d - 1.0 / o.influence_distance) / (d * d);
    f = f + push * grad;
  }
  return f;
}

EpisodeStats potential_field_rollout(const MapSpec& map, const ExperimentOptions& options, Vec2 start,
                                     const EpisodeLimits& limits, Rng& rng, Trajectory* trajectory) {
  const RobotOptions& r = options.robot;
  const World& w = *map.world;
  const double turn = r.reflex_turn_degrees * std::numbers::pi / 180.0;
  EpisodeStats s;
  s.start = start;
  s.straight_line = distance(start, map.target);
  Vec2 pos = start;
  double heading = 0.0;
  int straight_left = 0;
  auto record = [&] {
    if (trajectory) trajectory->push_back(pos);
  };
  record();
  s.reached = distance(pos, map.target) <= r.target_radius;
  while (!s.reached && s.simulation_steps < limits.max_simulation_steps && s.path_length < limits.max_path_length) {
    ++s.simulation_steps;
    if (straight_left > 0) {
      --straight_left;
    } else {
      const Vec2 f = potential_field_force(map, options.potential, pos);
      if (norm_sq(f) > 0) heading = std::atan2(f.y, f.x);
      ++s.learning_steps;
    }
    const Vec2 dir = direction(heading);
    if (!w.segment_free(pos, pos + r.sensor_range * dir)) {
      heading += rng.coin() ? turn : -turn;
      straight_left = r.reflex_straight_steps;
      ++s.reflexes;
      record();
      continue;
    }
    pos = pos + r.speed * dir;
    s.path_length += r.speed;
    record();  // the heading may change at every step: every point, so the polyline is the path
    s.reached = distance(pos, map.target) <= r.target_radius;
  }
  record();
  return s;
}

}  // namespace rbfnav
