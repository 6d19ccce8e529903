// The paper's learner (section 3): a robot moving at constant speed, a
// learning step every few simulation steps (greedy search, reward, TD update
// of V), the obstacle reflex and the stuck detector; one epoch runs from a
// random free start to the target. Every random draw comes from the run's own
// generator, so (map, options, seed) fixes the run.
//
// The step that reaches the target updates with r_p and the bootstrap term
// V(target) (the paper's formula has no special case there), whatever
// learner.bootstrap says: at the target the robot's position is the point
// any search would have chosen.
//
// What the robot knows: a Learner holds a RangeSensor (range_sensor.hpp),
// never the World. The ground truth moves the robot only through what the
// sensor reports (the reflex keeps it out of obstacles), and the experimenter
// draws each epoch's start from the map (World::sample_free, or the start
// curriculum, which is marked as ground truth). Two maps that differ only
// where the sensor never reaches give the same run, bit for bit.
//
// Thread safety: a Learner is one run's state; distinct Learners may run
// concurrently and share their NetworkStructure.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "rbfnav/learning/candidate_search.hpp"
#include "rbfnav/learning/episode.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/network/prbf_network.hpp"
#include "rbfnav/world/range_sensor.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/learning/prioritized_replay.hpp"
#include "rbfnav/learning/replay_memory.hpp"
#include "rbfnav/learning/td_update.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {

/// Builds the shared structure of a map's network from the options. Throws
/// OptionError (network.lattice_spacing) if the lattice would hold
/// NeuronLayout::kMaxLatticeSize centres or more.
std::shared_ptr<const NetworkStructure> make_network_structure(const MapSpec& map,
                                                               const ExperimentOptions& options);

/// The options as a run on `map` uses them: with learner.horizon > 0,
/// learner.gamma = 1 - R / (horizon * the map's diagonal). Throws
/// OptionError (learner.horizon) if that is below 0 (a map shorter than
/// R / horizon).
ExperimentOptions options_for_map(ExperimentOptions options, const MapSpec& map);

/// The network before learning: the structure with the initial values of
/// options.network.init, one per neuron. The network shares `structure`.
PrbfNetwork make_initial_network(std::shared_ptr<const NetworkStructure> structure,
                                 const MapSpec& map, const ExperimentOptions& options);

/// An episode's learning transitions in order (learner.path_replay replays
/// them backward), and where the greedy chain broke: an escape ends one
/// chain, and the next learning step starts another without a transition
/// between them.
struct LearningPath {
  std::vector<Transition> transitions;
  /// A break before transitions[k] for each k here, ascending (k may be
  /// transitions.size(): a break after the last).
  std::vector<std::size_t> breaks;
  void clear() {
    transitions.clear();
    breaks.clear();
  }
};

/// Runs one episode from `start` with `net`, the robot reading `sensor`,
/// toward `target`. learn: TD updates as the paper's section 3 (net
/// changes); otherwise a pure greedy rollout. rng draws the reflex turns and
/// escape directions. trajectory: appended to (not cleared) if not null;
/// the robot moves straight between its points, so the polyline is its
/// path. Nothing is kept after the call. scratch: a workspace to evaluate
/// in (reused across calls, it saves their allocations; the outcome is the
/// same), else the call's own. moved: if not null, the neurons the TD
/// updates move are added to it. replay: if not null, every learning transition
/// (x_{t-1}, r, x_t, at the target) is recorded in it. path: if not null,
/// appended with every learning transition in order and the chain's breaks.
EpisodeStats run_episode(PrbfNetwork& net, const RangeSensor& sensor, Vec2 target, const ExperimentOptions& options,
                         Vec2 start, bool learn, const EpisodeLimits& limits, Rng& rng, Trajectory* trajectory,
                         EvalWorkspace* scratch = nullptr, MovedNeurons* moved = nullptr,
                         ReplayMemory* replay = nullptr, LearningPath* path = nullptr);
/// The same with a RangeSensor on map.world (options.sensor) and map.target.
EpisodeStats run_episode(PrbfNetwork& net, const MapSpec& map, const ExperimentOptions& options,
                         Vec2 start, bool learn, const EpisodeLimits& limits, Rng& rng,
                         Trajectory* trajectory, EvalWorkspace* scratch = nullptr,
                         MovedNeurons* moved = nullptr, ReplayMemory* replay = nullptr);

/// A start curriculum's state between epochs (start_curriculum.hpp).
struct CurriculumState {
  double radius = 0.0;  ///< map units of shortest path
  int epochs = 0;       ///< epochs at the current radius
  int successes = 0;    ///< of those, reached within the budget
};

/// The graph planner's state between epochs (sensed_graph_planner.hpp).
struct SensingState {
  std::vector<Vec2> memory;         ///< the positions scanned from, in order (map units)
  long steps_since_plan = 0;        ///< learning steps since the last plan
  std::size_t changes_at_plan = 0;  ///< map changes at the last plan
  std::size_t walls_at_plan = 0;    ///< walls mapped at the last plan
  /// The last plan's value per node (SensedGraphPlanner::last_plan()).
  std::vector<double> plan_value;
};

class StartCurriculum;
class AnyAngleField;
class DynaPlanner;
class SensedGraphPlanner;

class Learner {
 public:
  /// A fresh run on `map`, sharing `structure` (from make_network_structure on
  /// the same map and options). options must have passed validate(). Keeps
  /// copies of map (sharing its world) and options. field: the map's
  /// any-angle field (AnyAngleField::for_map), shared, for the start
  /// curriculum; null: the Learner builds its own if curriculum.enabled.
  Learner(MapSpec map, std::shared_ptr<const NetworkStructure> structure, ExperimentOptions options,
          std::shared_ptr<const AnyAngleField> field = nullptr);
  ~Learner();
  Learner(Learner&&) noexcept;
  Learner& operator=(Learner&&) noexcept;

  /// One learning epoch from a random free start drawn from the run's
  /// generator (with curriculum.enabled, from the start curriculum); then
  /// learner.planning_sweeps planning sweeps (dyna_planner.hpp), then with
  /// learner.graph_planning the graph planner's sensing and plan
  /// (sensed_graph_planner.hpp). trajectory: appended to if not null. Throws
  /// std::runtime_error if no start can be drawn (World::sample_free).
  EpisodeStats run_epoch(Trajectory* trajectory = nullptr);
  /// After the last epoch: with learner.graph_planning, if the map changed
  /// since the last plan, plans once more (the replan cadence waits for
  /// learning steps that no longer come), so the trained network holds the
  /// values of all it sensed. Returns the nodes valued (0: no plan). Every
  /// run that ends (train, sweep, bench-map) calls it once, resumed or not.
  std::size_t finish_training();

  /// The run's network, owned by the Learner: valid while it lives.
  const PrbfNetwork& network() const { return net_; }
  PrbfNetwork& network() { return net_; }
  /// What the robot senses the world through.
  const RangeSensor& sensor() const { return sensor_; }
  const ExperimentOptions& options() const { return options_; }
  /// The run's generator: with the y values, its whole state between epochs
  /// (epochs start with fresh traces), which a checkpoint saves.
  const Rng& rng() const { return rng_; }
  /// Continues from a checkpoint: these y values (one per neuron, else
  /// std::invalid_argument) and generator state. Replaces the network's values,
  /// so spans from network().ys() are invalidated.
  void restore(std::vector<double> y, const std::array<std::uint64_t, 4>& rng_state,
               const std::optional<CurriculumState>& curriculum = std::nullopt);
  /// The start curriculum's state (nullopt without one): with y and the
  /// generator, what a checkpoint saves.
  std::optional<CurriculumState> curriculum_state() const;
  /// The planner's memory (learner.planning_sweeps > 0; else empty), which
  /// a checkpoint saves too, and its restore.
  std::vector<Vec2> planning_memory() const;
  void restore_planning_memory(std::vector<Vec2> memory);
  /// The graph planner's state (learner.graph_planning; else nullopt): the
  /// positions it sensed from and when it last planned, which a checkpoint
  /// saves, and its restore.
  std::optional<SensingState> sensing_state() const;
  void restore_sensing_state(const SensingState& state);
  /// The graph planner (learner.graph_planning; else null), to read: what
  /// it has mapped (nodes(), walls(), cell()), valid while the Learner lives.
  const SensedGraphPlanner* graph_planner() const { return graph_planner_.get(); }
  /// What the last epoch's replay phase did (zeros without replay).
  const ReplayStats& last_replay() const { return last_replay_; }
  /// The robot's transitions kept for replay (learner.replay_budget > 0;
  /// else null), which a checkpoint saves.
  const ReplayMemory* replay_memory() const { return replay_memory_.get(); }
  ReplayMemory* replay_memory() { return replay_memory_.get(); }

 private:
  void replay_path();  // learner.path_replay's passes over steps_

  // The experimenter's hand: each epoch's start is drawn from the map (the
  // one ground-truth read besides the curriculum's; nothing learned from).
  MapSpec drop_;
  ExperimentOptions options_;
  RangeSensor sensor_;
  Vec2 target_;
  double diagonal_;  // of the map's bounds: the epoch cap's scale
  PrbfNetwork net_;
  Rng rng_;
  ReplayStats last_replay_;
  std::unique_ptr<StartCurriculum> curriculum_;  // null unless curriculum.enabled
  std::unique_ptr<DynaPlanner> planner_;         // null unless learner.planning_sweeps > 0
  std::unique_ptr<SensedGraphPlanner> graph_planner_;  // null unless learner.graph_planning
  std::unique_ptr<ReplayMemory> replay_memory_;   // null unless learner.replay_budget > 0
  std::unique_ptr<PrioritizedReplay> replay_;     // (with it)
  LearningPath steps_;                            // learner.path_replay: the epoch's learning transitions
  // Reused by every epoch (no state carries over: their allocations only).
  EvalWorkspace scratch_;
  Trajectory path_;
  MovedNeurons moved_;  // by an epoch's TD updates (with graph planning, tracking() where it may)
};

/// `count` seeded random free starts, as epochs draw them. Throws
/// std::runtime_error if one cannot be drawn (World::sample_free).
std::vector<Vec2> draw_starts(const MapSpec& map, const ExperimentOptions& options, int count,
                              std::uint64_t seed);

}  // namespace rbfnav
