#include "rbfnav/learning/dyna_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rbfnav {

DynaOptions DynaOptions::from(const ExperimentOptions& o) {
  DynaOptions d;
  d.sweeps = o.learner.planning_sweeps;
  d.step = o.learner.planning_step;
  d.gamma = o.learner.gamma;
  d.reward_obstacle = o.learner.reward_obstacle;
  d.reward_target = o.learner.reward_target;
  d.reward_radius = o.robot.reward_radius;
  d.target_radius = o.robot.target_radius;
  d.search_radius = o.search_radius();
  d.candidates = o.learner.candidates;
  d.reachable_candidates = o.learner.reachable_candidates;
  d.candidate_reach = o.candidate_reach();
  d.search = o.search;
  return d;
}

DynaPlanner::DynaPlanner(const RangeSensor& sensor, Vec2 target, const DynaOptions& options)
    : sensor_(sensor),
      target_(target),
      options_(options),
      search_(options.candidates, options.search_radius, options.reachable_candidates, options.search,
              options.candidate_reach) {}

void DynaPlanner::remember(const std::vector<Vec2>& positions, const PrbfNetwork& net) {
  const DynaOptions& o = options_;
  const double sight = o.search_radius + o.target_radius;
  for (const Vec2& x : positions) {
    if (!cells_.insert(net.nearest(x)).second) continue;
    memory_.push_back(x);
    const double free_lb = sensor_.proximity_lower_bound(x);
    reward_.push_back(free_lb < o.reward_radius && sensor_.proximity(x, o.reward_radius) < o.reward_radius
                          ? static_cast<float>(o.reward_obstacle)
                          : 0.0f);
    const double d = distance(x, target_);
    sees_target_.push_back(d <= sight && d <= sensor_.range() && sensor_.reaches(x, target_));
    search_.admissible(sensor_, x, ws_, free_lb);
    candidates_.insert(candidates_.end(), ws_.candidate.begin(), ws_.candidate.end());
    first_.push_back(static_cast<std::uint32_t>(candidates_.size()));
  }
}

void DynaPlanner::restore(std::vector<Vec2> memory, const PrbfNetwork& net) {
  memory_.clear();
  reward_.clear();
  sees_target_.clear();
  first_.assign(1, 0);
  candidates_.clear();
  cells_.clear();
  remember(memory, net);
}

std::size_t DynaPlanner::sweep(PrbfNetwork& net) {
  const Vec2 target = target_;
  const DynaOptions& l = options_;
  const double step = l.search_radius;
  // Nearest the target first, so that one sweep carries values outward;
  // ties by memory order (deterministic).
  std::vector<std::uint32_t> order(memory_.size());
  std::iota(order.begin(), order.end(), 0u);
  std::vector<double> d(memory_.size());
  for (std::size_t k = 0; k < memory_.size(); ++k) d[k] = distance(memory_[k], target);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return d[a] < d[b]; });
  const double ceiling = l.reward_target / (1.0 - l.gamma);
  std::size_t backups = 0;
  for (int s = 0; s < l.sweeps; ++s)
    for (const std::uint32_t k : order) {
      const Vec2 x = memory_[k];
      double backup;
      if (sees_target_[k]) {
        backup = l.reward_target + l.gamma * net.value(target, ws_);
      } else {
        ws_.candidate.assign(candidates_.begin() + first_[k], candidates_.begin() + first_[k + 1]);
        const CandidateChoice c = search_.choose_admissible(net, x, ws_);
        if (!c.found) continue;
        backup = reward_[k] + l.gamma * c.value;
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
      const double change = l.step * (backup - v) / phi2;
      for (std::size_t i = 0; i < ws_.index.size(); ++i)
        net.set_y(ws_.index[i], net.y(ws_.index[i]) + change * ws_.phi[i]);
      ++backups;
    }
  return backups;
}

}  // namespace rbfnav
