#include "rbfnav/dyna_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rbfnav {

DynaPlanner::DynaPlanner(const MapSpec& map, const ExperimentOptions& options)
    : map_(map),
      options_(options),
      search_(options.learner.candidates, options.search_radius(), options.learner.reachable_candidates,
              options.search, options.candidate_reach()) {}

void DynaPlanner::remember(const std::vector<Vec2>& positions, const PrbfNetwork& net) {
  for (const Vec2& p : positions)
    if (cells_.insert(net.nearest(p)).second) memory_.push_back(p);
}

void DynaPlanner::restore(std::vector<Vec2> memory, const PrbfNetwork& net) {
  memory_.clear();
  cells_.clear();
  remember(memory, net);
}

std::size_t DynaPlanner::sweep(PrbfNetwork& net) {
  const World& world = *map_.world;
  const Vec2 target = map_.target;
  const LearnerOptions& l = options_.learner;
  const RobotOptions& r = options_.robot;
  const double step = options_.search_radius();
  // Nearest the target first, so that one sweep carries values outward;
  // ties by memory order (deterministic).
  std::vector<std::uint32_t> order(memory_.size());
  std::iota(order.begin(), order.end(), 0u);
  std::vector<double> d(memory_.size());
  for (std::size_t k = 0; k < memory_.size(); ++k) d[k] = distance(memory_[k], target);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return d[a] < d[b]; });
  const double ceiling = l.reward_target / (1.0 - l.gamma);
  std::size_t backups = 0;
  for (int s = 0; s < l.planning_sweeps; ++s)
    for (const std::uint32_t k : order) {
      const Vec2 x = memory_[k];
      double backup;
      if (d[k] <= step + r.target_radius && world.segment_free(x, target)) {
        backup = l.reward_target + l.gamma * net.value(target, ws_);
      } else {
        const double free_lb = world.clearance_lower_bound(x);
        const CandidateChoice c = search_.choose(net, world, x, ws_, free_lb);
        if (!c.found) continue;
        const double reward = free_lb < r.reward_radius && world.clearance(x) < r.reward_radius
                                  ? l.reward_obstacle
                                  : 0.0;
        backup = reward + l.gamma * c.value;
      }
      // No value exceeds that of a straight path to the target,
      // r_p / (1 - gamma) gamma^(|x - target| / R) (rewards are <= 0 but
      // r_p): clamped there, max backups over interpolated values cannot
      // drift upward.
      backup = std::min(backup, ceiling * std::pow(l.gamma, d[k] / step));
      const double v = net.covers(ws_.search, x) ? net.support_in(ws_.search, x, ws_) : net.support(x, ws_);
      // Normalized step: y += a delta phi / sum phi^2 moves V(x) itself by
      // a delta (a = learner.planning_step), whatever the support's width.
      double phi2 = 0.0;
      for (const double p : ws_.phi) phi2 += p * p;
      const double change = l.planning_step * (backup - v) / phi2;
      for (std::size_t i = 0; i < ws_.index.size(); ++i)
        net.set_y(ws_.index[i], net.y(ws_.index[i]) + change * ws_.phi[i]);
      ++backups;
    }
  return backups;
}

}  // namespace rbfnav
