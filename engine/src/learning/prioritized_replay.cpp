#include "rbfnav/learning/prioritized_replay.hpp"

#include "rbfnav/learning/td_update.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbfnav {

ReplayOptions ReplayOptions::from(const ExperimentOptions& o, Vec2 target) {
  ReplayOptions r;
  r.reward_target = o.learner.reward_target;
  r.search_radius = o.search_radius();
  r.target = target;
  r.step = o.learner.replay_step;
  r.threshold = o.learner.replay_threshold;
  r.gamma = o.learner.gamma;
  r.batch = o.learner.replay_batch;
  r.target_rule = o.learner.replay_target;
  return r;
}

namespace {

// Larger priority first; among equals the lower entry (a fixed order). (An
// object, not a function, so that the heap's calls inline it.)
struct Below {
  bool operator()(const std::pair<float, std::uint32_t>& a, const std::pair<float, std::uint32_t>& b) const {
    return a.first < b.first || (a.first == b.first && a.second > b.second);
  }
};
constexpr Below below;

}  // namespace

double PrioritizedReplay::target_of(const PrbfNetwork& net, const ReplayMemory& memory, std::uint32_t i,
                                    double v_to) {
  const Transition& t = memory.transitions()[i];
  double target = t.reward + o_.gamma * v_to;
  if (o_.target_rule == ReplayTarget::Best)
    memory.for_each_in_cell(i, [&](std::uint32_t j) {
      if (j == i) return;
      const Transition& s = memory.transitions()[j];
      target = std::max(target, s.reward + o_.gamma * net.value(s.to, value_ws_));
    });
  return std::min(target, straight_path_value(t.from, o_.target, o_.reward_target / (1.0 - o_.gamma), o_.gamma,
                                              o_.search_radius));
}

double PrioritizedReplay::delta_of(const PrbfNetwork& net, const ReplayMemory& memory, std::uint32_t i) {
  const Transition& t = memory.transitions()[i];
  const double v_from = net.support(t.from, support_ws_);
  return target_of(net, memory, i, net.value(t.to, value_ws_)) - v_from;
}

ReplayStats PrioritizedReplay::run_uniform(PrbfNetwork& net, const ReplayMemory& memory, std::size_t budget, Rng& rng) {
  ReplayStats stats;
  const std::vector<Transition>& ts = memory.transitions();
  if (ts.empty()) return stats;
  for (; stats.evaluated < budget; ++stats.evaluated) {
    // (next() % size: a bias below 2^-32 for a memory of 32-bit entry numbers)
    const auto i = static_cast<std::uint32_t>(rng.next() % ts.size());
    const double delta = delta_of(net, memory, i);
    if (!(std::abs(delta) > o_.threshold)) continue;
    gradient_step(net, support_ws_, o_.step * delta);
    ++stats.backups;
  }
  return stats;
}

void PrioritizedReplay::queue_due(const ReplayMemory& memory) {
  const std::vector<float>& priority = memory.priorities();
  const auto threshold = static_cast<float>(o_.threshold);
  heap_.clear();
  for (std::size_t i = 0; i < priority.size(); ++i)
    if (priority[i] > threshold) heap_.emplace_back(priority[i], static_cast<std::uint32_t>(i));
  std::make_heap(heap_.begin(), heap_.end(), below);
}

void PrioritizedReplay::push(std::uint32_t entry, float priority) {
  heap_.emplace_back(priority, entry);
  std::push_heap(heap_.begin(), heap_.end(), below);
}

bool PrioritizedReplay::pop_due(const std::vector<float>& priority, std::uint32_t& entry) {
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), below);
    const auto [p, i] = heap_.back();
    heap_.pop_back();
    if (p != priority[i]) continue;  // stale: raised or lowered since
    entry = i;
    return true;
  }
  return false;
}

void PrioritizedReplay::settle(std::vector<float>& priority, std::uint32_t i, double delta) {
  const auto rest = static_cast<float>(std::abs(1.0 - o_.step) * std::abs(delta));
  priority[i] = rest;
  if (rest > static_cast<float>(o_.threshold)) push(i, rest);
}

ReplayStats PrioritizedReplay::run(PrbfNetwork& net, ReplayMemory& memory, std::size_t budget) {
  memory.index_arrivals();  // first: it renumbers the entries the heap names
  queue_due(memory);
  if (o_.batch > 1) return run_batched(net, memory, budget);
  ReplayStats stats;
  std::uint32_t i;
  while (stats.evaluated < budget && pop_due(memory.priorities(), i)) back_up_one(net, memory, i, stats);
  return stats;
}

void PrioritizedReplay::back_up_one(PrbfNetwork& net, ReplayMemory& memory, std::uint32_t i, ReplayStats& stats) {
  std::vector<float>& priority = memory.priorities();
  const Transition& t = memory.transitions()[i];
  const double delta = delta_of(net, memory, i);
  ++stats.evaluated;
  if (!(std::abs(delta) > o_.threshold)) {
    priority[i] = static_cast<float>(std::abs(delta));
    return;
  }
  gradient_step(net, support_ws_, o_.step * delta);  // the online rule, eta = learner.replay_step
  ++stats.backups;
  settle(priority, i, delta);
  // The transitions into the support's reach: their V(x') moved.
  const auto raised = static_cast<float>(o_.gamma * o_.step * std::abs(delta));
  if (raised > static_cast<float>(o_.threshold))
    memory.raise_arrivals(t.from, net.structure().cutoff(), raised, i, [&](std::uint32_t j) { push(j, raised); });
}

namespace {

// The priority of an entry popped into the current batch: below every
// heap entry's, so that its other copies in the heap are stale.
constexpr float kInBatch = -1.0f;

}  // namespace

ReplayStats PrioritizedReplay::run_batched(PrbfNetwork& net, ReplayMemory& memory, std::size_t budget) {
  ReplayStats stats;
  std::vector<float>& priority = memory.priorities();
  const std::vector<Transition>& ts = memory.transitions();
  const double extent = kGroupCells * net.structure().layout().lattice().spacing;
  while (stats.evaluated < budget && !heap_.empty()) {
    batch_.clear();
    const std::size_t want = std::min<std::size_t>(static_cast<std::size_t>(o_.batch), budget - stats.evaluated);
    std::uint32_t i;
    while (batch_.size() < want && pop_due(priority, i)) {
      priority[i] = kInBatch;
      batch_.push_back(i);
    }
    std::sort(batch_.begin(), batch_.end());  // entry order: by the lattice cell of x'
    for (std::size_t a = 0; a < batch_.size();) {
      const Transition& first = ts[batch_[a]];
      Vec2 lo{std::min(first.from.x, first.to.x), std::min(first.from.y, first.to.y)};
      Vec2 hi{std::max(first.from.x, first.to.x), std::max(first.from.y, first.to.y)};
      std::size_t b = a + 1;
      for (; b < batch_.size(); ++b) {
        const Transition& t = ts[batch_[b]];
        const Vec2 l{std::min({lo.x, t.from.x, t.to.x}), std::min({lo.y, t.from.y, t.to.y})};
        const Vec2 h{std::max({hi.x, t.from.x, t.to.x}), std::max({hi.y, t.from.y, t.to.y})};
        if (h.x - l.x > extent || h.y - l.y > extent) break;
        lo = l;
        hi = h;
      }
      if (b - a == 1)  // (alone, as a move too long to share a group: one backup's own gathers)
        back_up_one(net, memory, batch_[a], stats);
      else
        back_up_group(net, memory, a, b, lo, hi, stats);
      a = b;
    }
  }
  return stats;
}

void PrioritizedReplay::back_up_group(PrbfNetwork& net, ReplayMemory& memory, std::size_t a, std::size_t b, Vec2 lo,
                                      Vec2 hi, ReplayStats& stats) {
  std::vector<float>& priority = memory.priorities();
  const std::vector<Transition>& ts = memory.transitions();
  const auto threshold = static_cast<float>(o_.threshold);
  const double cutoff = net.structure().cutoff();
  const Vec2 centre = 0.5 * (lo + hi);
  const double reach = 0.5 * distance(lo, hi);  // every point of the group within it of centre
  net.gather(centre, reach + cutoff, group_, value_ws_);
  // The held targets: V(x') of the whole group in one batched call.
  const std::size_t k = b - a;
  qx_.resize(k);
  qy_.resize(k);
  num_.resize(k);
  den_.resize(k);
  extra_num_.resize(k);
  extra_den_.resize(k);
  targets_.resize(k);
  for (std::size_t j = 0; j < k; ++j) {
    const Vec2 to = ts[batch_[a + j]].to;
    qx_[j] = static_cast<float>(to.x - group_.origin.x);
    qy_[j] = static_cast<float>(to.y - group_.origin.y);
  }
  const std::size_t need = PrbfNetwork::sums_scratch_floats(group_);
  if (scratch_.size() < need) scratch_.resize(need);
  net.sums_in(group_, k, qx_.data(), qy_.data(), num_.data(), den_.data(), extra_num_.data(), extra_den_.data(),
              scratch_.data());
  for (std::size_t j = 0; j < k; ++j) {
    const std::uint32_t i = batch_[a + j];
    const double v_to = den_[j] > 0.0 ? num_[j] / den_[j] : net.value(ts[i].to, value_ws_);
    targets_[j] = target_of(net, memory, i, v_to);
  }
  // The backups, in turn, over the same gather.
  double largest = 0.0;
  for (std::size_t j = 0; j < k; ++j) {
    const std::uint32_t i = batch_[a + j];
    if (!net.covers(group_, ts[i].from)) net.refresh(group_);  // (after a support that fell back to the nearest neuron)
    // (min_phi eps, the truncation tolerance: the step moves the neurons
    // within the radius where phi can reach eps, not the whole gather.)
    const double delta = targets_[j] - net.support_in_f32(group_, ts[i].from, support_ws_, net.structure().tolerance());
    ++stats.evaluated;
    if (!(std::abs(delta) > o_.threshold)) {
      priority[i] = static_cast<float>(std::abs(delta));
      continue;
    }
    net.step_in(group_, support_ws_, o_.step * delta);
    ++stats.backups;
    settle(priority, i, delta);
    largest = std::max(largest, std::abs(delta));
  }
  // The transitions into the reach of the group's changes: their V(x') moved.
  const auto raised = static_cast<float>(o_.gamma * o_.step * largest);
  if (raised > threshold)
    memory.raise_arrivals(centre, reach + cutoff, raised, std::numeric_limits<std::uint32_t>::max(),
                          [&](std::uint32_t j) { push(j, raised); });
}

}  // namespace rbfnav
