#include "rbfnav/scoring/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "rbfnav/scoring/dstar_lite_robot.hpp"
#include "rbfnav/scoring/potential_field.hpp"

namespace rbfnav {

namespace {

// Scores `policy(start, limits, rng)` from the seeded starts.
template <class Policy>
EvalSummary score(const MapSpec& map, const ExperimentOptions& options, std::uint64_t seed,
                  const AnyAngleField* field, Policy&& policy) {
  std::optional<AnyAngleField> own;
  if (!field) field = &own.emplace(AnyAngleField::for_map(map));
  const EvalOptions& e = options.eval;
  const std::vector<Vec2> starts = draw_starts(map, options, e.starts, seed);
  EvalSummary s;
  s.starts = e.starts;
  s.min_clearance = std::numeric_limits<double>::infinity();
  int successes = 0;
  const Box b = map.world->bounds();
  const double diagonal = std::hypot(b.width(), b.height());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    Rng rng(seed, /*stream=*/100 + i);
    const double straight = distance(starts[i], map.target);
    double shortest = field->distance(starts[i]);
    if (!std::isfinite(shortest)) shortest = straight;  // not expected: starts are joined to the target
    const EpisodeLimits limits{options.max_epoch_simulation_steps(diagonal),
                               e.budget_factor * shortest + e.budget_extra_steps * options.search_radius()};
    Rollout out;
    out.stats = policy(starts[i], limits, rng, &out.path);
    out.stats.min_clearance = path_min_clearance(*map.world, out.path);
    const EpisodeStats& r = out.stats;
    out.shortest = shortest;
    out.budget = limits.max_path_length;
    out.success = r.reached && r.path_length <= limits.max_path_length;
    out.path_ratio = r.path_length / std::max(shortest - options.robot.target_radius, 1e-9);
    s.mean_reflexes += r.reflexes;
    s.min_clearance = std::min(s.min_clearance, r.min_clearance);
    s.mean_min_clearance += r.min_clearance;
    if (out.success) {
      ++successes;
      s.mean_path_length += r.path_length;
      s.mean_straight_line += straight;
      s.mean_shortest_path += shortest;
      s.mean_straight_ratio += r.path_length / straight;
      s.mean_path_ratio += out.path_ratio;
      s.worst_path_ratio = std::max(s.worst_path_ratio, out.path_ratio);
      s.mean_learning_steps += static_cast<double>(r.learning_steps);
    }
    s.rollouts.push_back(out);
  }
  s.successes = successes;
  s.success_rate = static_cast<double>(successes) / e.starts;
  s.mean_reflexes /= e.starts;
  s.mean_min_clearance /= e.starts;
  if (successes > 0) {
    for (double* v : {&s.mean_path_length, &s.mean_straight_line, &s.mean_shortest_path, &s.mean_straight_ratio,
                      &s.mean_path_ratio, &s.mean_learning_steps})
      *v /= successes;
  }
  return s;
}

}  // namespace

EvalSummary evaluate(const PrbfNetwork& net, const MapSpec& map, const ExperimentOptions& options,
                     std::uint64_t seed, const AnyAngleField* field) {
  PrbfNetwork copy = net;  // rollouts do not learn; the copy keeps `net` const
  const RangeSensor sensor(map.world, options.sensor);
  EvalWorkspace ws;
  return score(map, options, seed, field, [&](Vec2 start, const EpisodeLimits& limits, Rng& rng, Trajectory* path) {
    return run_episode(copy, sensor, map.target, options, start, /*learn=*/false, limits, rng, path, &ws);
  });
}

EvalSummary evaluate_potential_field(const MapSpec& map, const ExperimentOptions& options, std::uint64_t seed,
                                     const AnyAngleField* field) {
  return score(map, options, seed, field, [&](Vec2 start, const EpisodeLimits& limits, Rng& rng, Trajectory* path) {
    return potential_field_rollout(map, options, start, limits, rng, path);
  });
}

EvalSummary evaluate_dstar_lite(const MapSpec& map, const ExperimentOptions& options, std::uint64_t seed,
                                const AnyAngleField* field, const DStarLiteRobot* mapped) {
  const RangeSensor sensor(map.world, options.sensor);
  std::optional<DStarLiteRobot> fresh;
  if (!mapped) fresh.emplace(sensor, map.target, DStarLiteOptions::from(options));
  return score(map, options, seed, field, [&](Vec2 start, const EpisodeLimits& limits, Rng& rng, Trajectory* path) {
    DStarLiteRobot robot = mapped ? *mapped : *fresh;  // each rollout from the same knowledge
    return robot.run(start, limits, rng, path);
  });
}

double path_min_clearance(const World& world, const Trajectory& path) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  double best = world.clearance(path.front());
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 a = path[k - 1], b = path[k];
    // A 1-Lipschitz clearance: no point of [a, b] is below either end's
    // lower bound less half the length. Only the others are searched.
    const double half = 0.5 * distance(a, b);
    if (std::min(world.clearance_lower_bound(a), world.clearance_lower_bound(b)) - half >= best) continue;
    best = world.segment_clearance(a, b, best);
  }
  return best;
}

}  // namespace rbfnav
