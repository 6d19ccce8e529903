#include "rbfnav/scoring/potential_field.hpp"

#include <algorithm>
#include <cmath>

#include "rbfnav/base/rng.hpp"
#include "rbfnav/learning/robot.hpp"
#include "rbfnav/world/range_sensor.hpp"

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
  const RangeSensor sensor(map.world, options.sensor);
  Robot robot(sensor, options.robot, map.target, start, trajectory);
  EpisodeStats& s = robot.stats();
  robot.record();
  s.reached = robot.at_target();
  while (!s.reached && s.simulation_steps < limits.max_simulation_steps && s.path_length < limits.max_path_length) {
    if (robot.going_straight()) {
      robot.count_straight_step();
    } else {
      const Vec2 f = potential_field_force(map, options.potential, robot.position());
      if (norm_sq(f) > 0) robot.set_heading(std::atan2(f.y, f.x));
      ++s.learning_steps;
    }
    if (robot.step(rng) == Robot::Step::Reflex) continue;  // (a reflex records its point)
    robot.record();  // the heading may change at every step: every point, so the polyline is the path
  }
  robot.record();
  return s;
}

}  // namespace rbfnav
