#include "rbfnav/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbfnav {

EvalSummary evaluate(const PrbfNetwork& net, const MapSpec& map, const ExperimentOptions& options,
                     std::uint64_t seed) {
  const EvalOptions& e = options.eval;
  const std::vector<Vec2> starts = draw_starts(map, options, e.starts, seed);
  PrbfNetwork copy = net;  // rollouts do not learn; the copy keeps `net` const
  EvalSummary s;
  s.starts = e.starts;
  s.min_clearance = std::numeric_limits<double>::infinity();
  int successes = 0;
  const Box b = map.world->bounds();
  const double diagonal = std::hypot(b.width(), b.height());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    Rng rng(seed, /*stream=*/100 + i);
    const double straight = distance(starts[i], map.target);
    const EpisodeLimits limits{options.max_epoch_simulation_steps(diagonal),
                               e.budget_factor * straight + e.budget_extra_steps * options.search_radius()};
    const EpisodeStats r = run_episode(copy, map, options, starts[i], /*learn=*/false, limits, rng, nullptr);
    s.mean_reflexes += r.reflexes;
    s.min_clearance = std::min(s.min_clearance, r.min_clearance);
    s.mean_min_clearance += r.min_clearance;
    const bool success = r.reached && r.path_length <= limits.max_path_length;
    s.rollouts.push_back({r, limits.max_path_length, success});
    if (success) {
      ++successes;
      s.mean_path_length += r.path_length;
      s.mean_straight_line += straight;
      s.mean_path_ratio += r.path_length / straight;
      s.mean_learning_steps += static_cast<double>(r.learning_steps);
    }
  }
  s.success_rate = static_cast<double>(successes) / e.starts;
  s.mean_reflexes /= e.starts;
  s.mean_min_clearance /= e.starts;
  if (successes > 0) {
    s.mean_path_length /= successes;
    s.mean_straight_line /= successes;
    s.mean_path_ratio /= successes;
    s.mean_learning_steps /= successes;
  }
  return s;
}

}  // namespace rbfnav
