#include "rbfnav/learning/prioritized_replay.hpp"

#include "rbfnav/learning/td_update.hpp"

#include <algorithm>
#include <cmath>

namespace rbfnav {

ReplayOptions ReplayOptions::from(const ExperimentOptions& o, Vec2 target) {
  ReplayOptions r;
  r.reward_target = o.learner.reward_target;
  r.search_radius = o.search_radius();
  r.target = target;
  r.step = o.learner.replay_step;
  r.threshold = o.learner.replay_threshold;
  r.gamma = o.learner.gamma;
  return r;
}

namespace {

// Larger priority first; among equals the lower entry (a fixed order).
bool below(const std::pair<float, std::uint32_t>& a, const std::pair<float, std::uint32_t>& b) {
  return a.first < b.first || (a.first == b.first && a.second > b.second);
}

}  // namespace

double PrioritizedReplay::delta_of(const PrbfNetwork& net, const Transition& t) {
  const double v_from = net.support(t.from, support_ws_);
  const double target = t.reward + o_.gamma * net.value(t.to, value_ws_);
  const double ceiling =
      straight_path_value(t.from, o_.target, o_.reward_target / (1.0 - o_.gamma), o_.gamma, o_.search_radius);
  return std::min(target, ceiling) - v_from;
}

ReplayStats PrioritizedReplay::run_uniform(PrbfNetwork& net, const ReplayMemory& memory, std::size_t budget, Rng& rng) {
  ReplayStats stats;
  const std::vector<Transition>& ts = memory.transitions();
  if (ts.empty()) return stats;
  for (; stats.evaluated < budget; ++stats.evaluated) {
    // (next() % size: a bias below 2^-32 for a memory of 32-bit entry numbers)
    const Transition& t = ts[static_cast<std::size_t>(rng.next() % ts.size())];
    const double delta = delta_of(net, t);
    if (!(std::abs(delta) > o_.threshold)) continue;
    gradient_step(net, support_ws_, o_.step * delta);
    ++stats.backups;
  }
  return stats;
}

ReplayStats PrioritizedReplay::run(PrbfNetwork& net, ReplayMemory& memory, std::size_t budget) {
  ReplayStats stats;
  std::vector<float>& priority = memory.priorities();
  const std::vector<Transition>& ts = memory.transitions();
  const auto threshold = static_cast<float>(o_.threshold);
  heap_.clear();
  for (std::size_t i = 0; i < ts.size(); ++i)
    if (priority[i] > threshold) heap_.emplace_back(priority[i], static_cast<std::uint32_t>(i));
  std::make_heap(heap_.begin(), heap_.end(), below);
  memory.index_arrivals();
  const double cutoff = net.structure().cutoff();
  const auto push = [&](std::uint32_t j, float p) {
    heap_.emplace_back(p, j);
    std::push_heap(heap_.begin(), heap_.end(), below);
  };
  while (stats.evaluated < budget && !heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), below);
    const float p = heap_.back().first;
    const std::uint32_t i = heap_.back().second;  // not a structured binding: lambdas below capture it
    heap_.pop_back();
    if (p != priority[i]) continue;  // stale: raised or lowered since
    const Transition& t = ts[i];
    const double delta = delta_of(net, t);
    ++stats.evaluated;
    if (!(std::abs(delta) > o_.threshold)) {
      priority[i] = static_cast<float>(std::abs(delta));
      continue;
    }
    gradient_step(net, support_ws_, o_.step * delta);  // the online rule, eta = learner.replay_step
    ++stats.backups;
    const auto rest = static_cast<float>(std::abs(1.0 - o_.step) * std::abs(delta));
    priority[i] = rest;
    if (rest > threshold) push(i, rest);
    // The transitions into the support's reach: their V(x') moved.
    const auto raised = static_cast<float>(o_.gamma * o_.step * std::abs(delta));
    if (raised > threshold) memory.raise_arrivals(t.from, cutoff, raised, i, [&](std::uint32_t j) { push(j, raised); });
  }
  return stats;
}

}  // namespace rbfnav
