// Prioritized sweeping over the robot's own transitions (Moore and Atkeson
// 1993; prioritized experience replay, Schaul et al. 2016): between epochs
// (and with learner.replay_interval every so many learning steps of one)
// the learner backs up remembered transitions (replay_memory.hpp), the
// largest TD error first, so that values spread along the ways the robot
// has driven without its driving them again.
//
// A backup of transition (x, r, x'): delta = r + gamma V(x') - V(x), then
// the online rule's gradient step over x's truncated support,
//   y_p <- y_p + step * delta * phi_p(x)   (step: learner.replay_step).
// After it, every transition arriving within the network's cutoff
// of x (whose V(x') just moved) has its priority raised to at least
// gamma * step * |delta|. The target r + gamma V(x') is clamped to the
// value of a straight path from x, r_p / (1 - gamma) gamma^(|x - target| /
// R), which no path beats (the fixed target is known to the robot): backups
// over interpolated values would otherwise drift upward. Each popped
// transition's delta is computed afresh
// before it is backed up, and one with |delta| <= threshold is set aside.
//
// No wall is assumed: every backup is along a move the robot made, with the
// reward it got.
//
// Which target (learner.replay_target). Own: each transition's own
// r + gamma V(x'). Replayed to convergence, that is TD(0) evaluation of the
// mix of every move remembered, the early wandering ones and the reflexes
// included, not of the greedy policy: on env3 (model-free preset, budget
// 2) it first speeds learning (10 epochs: success 0.854 against 0.714
// without replay, seeds 1-5) and then erodes V (seed 1, lambda 0: V next
// to the target 248 after 20 epochs, 208 after 40) until the policy fails
// (200 epochs: 0.653 over 10 seeds, against 1.000 without replay). Best:
// the largest r + gamma V(x') over the remembered moves from the lattice
// cell of x (one per direction), a max over moves the robot made, not over
// places: a backup of a deterministic world's Bellman optimality equation
// restricted to the actions tried. On env3 it holds (0.941; 0.981 in
// batches of 256); its cost is one more V(x') per remembered direction of
// the cell (up to learner.replay_directions), evaluated alone. Where
// optimistic values of corridors never driven lie behind a move's x', the
// max carries them (lak303d: 0.459 against 0.671 with own targets and 0.770
// without replay, 10 seeds x 3 targets): docs/replay_comparison.md,
// docs/design/replay.md.
//
// Batches (learner.replay_batch = B > 1): the B most urgent transitions are
// popped at once and taken in entry order (the memory orders its entries by
// the lattice cell of x', so neighbours follow one another), in groups
// whose points (x and x') fit in a square of kGroupCells lattice cells.
// A group is backed up through one gather around it: the targets
// r + gamma V(x') of all its transitions first, from one call of the
// batched kernel (PrbfNetwork::sums_in), then each backup in turn, V(x) and
// its support from the same gather, which each step keeps current
// (PrbfNetwork::step_in). Stability: within a group the targets are held,
// as a DQN target network held for one group; each backup is then a relaxed
// projection of y onto the hyperplane V(x) = target (Kaczmarz's method)
// with relaxation step sum phi^2 <= step <= 1 < 2, which moves V(x) toward
// its target by that share of the gap and never past it, and moves no
// other transition's held target (exactly so where no step turns a y's
// sign, which changes that neuron's width and so the normalization: the
// one-at-a-time rule shares that caveat). The targets lag by at most one group;
// the group's end raises, as one backup would, the transitions arriving
// within the cutoff of any of its points (one disc around the group) to
// gamma * step * the group's largest |delta|, the group's own included
// (their x' moved with their neighbours' steps). The sums over the group's
// gather (a superset of each point's cutoff ball) are within the
// truncation bound as the one-point sums are, but not the same bits: a
// batched run differs from B = 1.
//
// run_uniform() is the baseline without priorities (experience replay as
// in Lin 1992 and DQN): `budget` transitions drawn uniformly at random,
// with replacement, from the run's random stream, each backed up the same
// way (the same delta, step and threshold); priorities are left alone.
//
// Thread safety: one per run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "rbfnav/base/rng.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/learning/replay_memory.hpp"
#include "rbfnav/network/prbf_network.hpp"

namespace rbfnav {

/// What replay takes of an experiment's options (every field from from()).
struct ReplayOptions {
  double step = 0;             ///< learner.replay_step
  double threshold = 0;        ///< learner.replay_threshold
  double gamma = 0;            ///< learner.gamma
  double reward_target = 0;    ///< learner.reward_target (r_p)
  double search_radius = 0;    ///< R, map units
  int batch = 1;               ///< learner.replay_batch
  ReplayTarget target_rule = ReplayTarget::Own;  ///< learner.replay_target
  Vec2 target;                 ///< the fixed target (map units; the robot knows it)
  static ReplayOptions from(const ExperimentOptions& options, Vec2 target);
};

/// What replay did: one phase (run(), run_uniform()), or an epoch's
/// phases (Learner::last_replay(): learner.replay_interval).
struct ReplayStats {
  std::size_t evaluated = 0;  ///< transitions whose delta was computed (the budget's unit)
  std::size_t backups = 0;    ///< of those, backed up (|delta| > threshold)
  std::size_t phases = 0;     ///< replay phases run (not written to replay.csv)
};

class PrioritizedReplay {
 public:
  /// A batch's groups fit in squares of this many lattice cells a side.
  static constexpr double kGroupCells = 16.0;
  explicit PrioritizedReplay(const ReplayOptions& options) : o_(options) {}
  /// Backs up transitions of `memory` on `net`, most urgent first, until
  /// `budget` transitions were evaluated or none is above the threshold.
  /// Updates the memory's priorities.
  ReplayStats run(PrbfNetwork& net, ReplayMemory& memory, std::size_t budget);
  /// Backs up `budget` transitions of `memory` drawn uniformly by rng.
  ReplayStats run_uniform(PrbfNetwork& net, const ReplayMemory& memory, std::size_t budget, Rng& rng);

 private:
  // Entry i's target, r + gamma V(x') from v_to = V(x') (with
  // ReplayTarget::Best the largest over the entries from x's cell, theirs
  // evaluated here), clamped to the straight path's value.
  double target_of(const PrbfNetwork& net, const ReplayMemory& memory, std::uint32_t i, double v_to);
  // Entry i's target - V(x), with the support of x left in support_ws_ for
  // the step.
  double delta_of(const PrbfNetwork& net, const ReplayMemory& memory, std::uint32_t i);

  // The entries above the threshold onto heap_.
  void queue_due(const ReplayMemory& memory);
  void push(std::uint32_t entry, float priority);
  // Pops heap_ down to its first entry that is not stale (its priority
  // still the memory's) into `entry`; false when none is left.
  bool pop_due(const std::vector<float>& priority, std::uint32_t& entry);
  // After entry i's backup of `delta`: its priority the TD error left,
  // |1 - step| |delta|, queued again if above the threshold.
  void settle(std::vector<float>& priority, std::uint32_t i, double delta);
  // The backup of entry i alone (fresh values, its own gathers), its
  // priority and its predecessors' after it.
  void back_up_one(PrbfNetwork& net, ReplayMemory& memory, std::uint32_t i, ReplayStats& stats);
  // run() with o_.batch > 1 (memory indexed, heap_ filled).
  ReplayStats run_batched(PrbfNetwork& net, ReplayMemory& memory, std::size_t budget);
  // Backs up the group batch_[a, b) (points within the box lo-hi).
  void back_up_group(PrbfNetwork& net, ReplayMemory& memory, std::size_t a, std::size_t b, Vec2 lo, Vec2 hi,
                     ReplayStats& stats);

  ReplayOptions o_;
  EvalWorkspace support_ws_, value_ws_;
  std::vector<std::pair<float, std::uint32_t>> heap_;  // (priority, entry); stale where the memory's differs
  // Batches: the popped entries, the group's gather and its sums.
  std::vector<std::uint32_t> batch_;
  Neighbourhood group_;
  std::vector<float> qx_, qy_, scratch_;
  std::vector<double> num_, den_, extra_num_, extra_den_, targets_;
};

}  // namespace rbfnav
