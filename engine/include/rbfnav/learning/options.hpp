// Every parameter of an experiment, grouped by the component that uses it.
// Each field's key, meaning, range, presets and the paper's value are its
// row of the parameter table (parameters.cpp; `rbfnav params --markdown`),
// written once; the initialisers here are the paper preset. Three presets,
// named for what they learn from:
//   paper       the paper's rules and values; what it leaves open, as the
//               member initialisers below;
//   model-free  the paper's robot with the departures that make TD learn
//               (optimistic values, gradient updates with traces, reachable
//               candidates, gamma 0.99): updates only from the robot's own
//               transitions and rewards, no map, no planner;
//   mapping     model-free plus graph planning: the robot builds an
//               occupancy map from its range sensor and plans V on it,
//               TD where it has not sensed.
// `default` names the preset the measurements favour; why each departs:
// docs/learning.md.
//
// Units: lengths in map units, steps in simulation steps unless named
// "learning steps". validate() checks everything, once, at the boundary:
// the table's ranges, then what relates two parameters.
#pragma once

#include <algorithm>

#include <cstdint>
#include <optional>
#include <string>

#include "rbfnav/base/geometry.hpp"
#include "rbfnav/network/spatial_index.hpp"
#include "rbfnav/world/map_options.hpp"
#include "rbfnav/world/sensor_options.hpp"

namespace rbfnav {

/// How V is initialised before learning.
enum class InitRule {
  Bump,        ///< paper eq. 6: B exp(-|x_p - x_T|^2 / (2 sigma_T^2))
  Optimistic,  ///< V_T gamma^(|x_p - x_T| / R), V_T = r_p / (1 - gamma)
};

/// Which neurons a TD error changes.
enum class UpdateRule {
  Nearest,   ///< paper eq. 7': only the neuron nearest x_{t-1}
  Gradient,  ///< semi-gradient: every neuron of x_{t-1}'s support, by phi_p(x_{t-1})
};

/// How eligibility traces accumulate (when lambda > 0).
enum class TraceRule { Accumulating, Replacing };

/// Which remembered transitions a replay phase backs up (prioritized_replay.hpp).
enum class ReplayOrder {
  Prioritized,  ///< the largest TD error first, predecessors re-queued (prioritized sweeping)
  Uniform,      ///< drawn uniformly at random, with replacement (experience replay: Lin 1992)
};

/// The target of a replayed backup of transition (x, r, x').
enum class ReplayTarget {
  Own,   ///< its own r + gamma V(x') (TD(0): values the mix of remembered moves)
  Best,  ///< the best r + gamma V(x') of the remembered moves from x's lattice cell (a max over moves made)
};

/// The V(x_t) of the TD target.
enum class BootstrapRule {
  Position,  ///< V at the robot's actual position at the learning step
  Chosen,    ///< V of the point the previous greedy search chose
};

struct NetworkOptions {
  /// h: spacing of the lattice of centres. The paper places neurons
  /// "uniformly", spacing not given.
  double lattice_spacing = 1.0;
  /// sigma of neurons with y <= 0. Not given by the paper.
  double sigma_negative = 0.5;
  /// sigma of neurons with y > 0, over sigma_negative.
  double positive_width_ratio = 2.0;
  /// eps: |V_truncated - V_dense| <= eps * max |y| (truncation.hpp).
  double truncation_tolerance = 1e-6;
  InitRule init = InitRule::Bump;
  /// B of eq. 6.
  double init_peak = 10.0;
  /// sigma_T of eq. 6 as a fraction of the map's larger side ("dependent on
  /// the environment size"; not given).
  double init_sigma_scale = 0.5;
  /// network.init optimistic: V_T gamma^(detour d / R), the value of a path
  /// this many times the straight line d to the target (1: the straight
  /// line, which no path beats; more: less optimism where the robot has not
  /// been). >= 1.
  double init_detour = 1.0;
  /// The spatial index: lattice (index arithmetic) or kdtree (nanoflann).
  IndexKind index = IndexKind::Lattice;
  /// Leave out the lattice neurons deeper inside obstacles than R + the
  /// truncation cutoff (grid maps). No sum the robot evaluates reaches them
  /// (its queries are within R of free space), so learning is unchanged, bit
  /// for bit; the network's memory drops with the deep-blocked area, less 4
  /// bytes per lattice slot (the slot ranks). Only V deep inside obstacles
  /// (value_*.csv) changes.
  bool prune_deep_obstacles = false;
};

struct RobotOptions {
  /// Distance per simulation step (constant speed; not given).
  double speed = 0.1;
  /// Simulation steps per learning step.
  int steps_per_learning_step = 10;
  /// How far ahead the reflex's ray looks for an obstacle on the way (not
  /// given); must be >= speed so the robot never moves into an obstacle,
  /// and <= sensor.range.
  double sensor_range = 0.3;
  /// The reflex turn, degrees, left or right at random.
  double reflex_turn_degrees = 135.0;
  /// Straight simulation steps after a reflex turn ("a given number").
  int reflex_straight_steps = 10;
  /// The "neighbourhood": r_n when an obstacle is closer than this.
  double reward_radius = 0.3;
  /// The target counts as reached within this distance ("a given accuracy").
  double target_radius = 0.3;
};

struct LearnerOptions {
  /// K: candidate points on the circle of the greedy search (not given).
  int candidates = 32;
  /// Only candidates the robot can reach in a straight line.
  bool reachable_candidates = false;
  /// With reachable_candidates: only candidates the robot can reach without
  /// a reflex, its sensor (robot.sensor_range ahead) clear at every
  /// simulation step on the way: the segment tested reaches
  /// R + sensor_range - speed, not R (ExperimentOptions::candidate_reach()).
  bool reflex_free_candidates = false;
  /// Where the target lies within R + robot.target_radius and the sensor's
  /// ray toward it reaches it, the robot steps into it instead of onto the
  /// circle: the step the graph planner's Bellman equation counts on (a
  /// target in sight), worth V_T, the largest value there is (V at the
  /// target, a blend with the neurons around it, can be lower than on the
  /// circle beside a thin wall). Without it a robot beside a target near a
  /// wall circles it: the candidates toward the wall are not reachable,
  /// the others overshoot.
  bool target_candidate = false;
  double reward_obstacle = -0.1;  ///< r_n
  double reward_target = 2.5;     ///< r_p
  double eta = 0.1;               ///< eta, the TD step size
  double gamma = 0.9;             ///< discount per learning step
  /// If > 0, gamma comes from the map instead (options_for_map): 1 - R /
  /// (horizon * the map's diagonal), so the target's pull over one diagonal
  /// of path is about e^(-1 / horizon) of V_T, whatever the map's size
  /// (0.99 per step fades to 4e-5 over 1000 steps, below one wall
  /// penalty). >= 0.
  double horizon = 0.0;
  UpdateRule update = UpdateRule::Nearest;
  BootstrapRule bootstrap = BootstrapRule::Position;
  /// TD(lambda) traces; 0 disables them (the paper has none).
  double lambda = 0.0;
  TraceRule traces = TraceRule::Accumulating;
  /// Traces below this are dropped, to keep them sparse.
  double trace_threshold = 1e-3;
  /// Learning steps between stuck checks.
  int stuck_check_interval = 500;
  /// Stuck if the robot moved less than this since the last check.
  double stuck_threshold = 3.0;
  /// Simulation steps of random-direction escape once stuck.
  int escape_steps = 300;
  /// An epoch that has not reached the target after a path this many times
  /// the map's diagonal ends as a failure (the paper has no cap). 70: about
  /// 20000 simulation steps on the 20 x 20 maps; scales with the map.
  double max_epoch_length = 70.0;
  /// Random starts keep at least this clearance ...
  double start_clearance = 0.5;
  /// ... and at least this distance from the target.
  double start_min_distance = 2.0;
  /// Dyna-style planning sweeps over the visited positions after each
  /// epoch (dyna_planner.hpp); 0: none.
  int planning_sweeps = 0;
  /// Share of the difference to its backup by which a planning backup
  /// moves V(x), (0, 1].
  double planning_step = 0.2;
  /// Plan on the sensed map after each epoch (sensed_graph_planner.hpp):
  /// the robot scans with its range sensor (sensor.*) from every lattice
  /// cell it enters, keeps an occupancy map of the lattice cells, and the
  /// network's values are set from the Bellman equation on the cells known
  /// free.
  bool graph_planning = false;
  /// Graph planning plans again once it has sensed something new and the
  /// epochs since its last plan made this many learning steps per node of
  /// its graph (sensed_graph_planner.hpp); 0: after every epoch. >= 0.
  double replan_steps_per_node = 0.1;
  /// Graph planning's last plan, after the last epoch, values only paths
  /// through cells known free, and the cells around them pessimistically
  /// (SensedGraphPlanner::plan_to_exploit): the trained V leads where the
  /// robot knows a way, not to the unknown cells it would explore next.
  bool exploit_final_plan = false;
  /// Replay of the robot's own transitions after each epoch (and during
  /// it: replay_interval; prioritized_replay.hpp; which ones: replay_order): transitions
  /// evaluated per learning step of the epoch; 0: no replay. >= 0.
  double replay_budget = 0.0;
  /// Which transitions replay backs up: prioritized, or uniform (the
  /// baseline: drawn from the run's random stream).
  ReplayOrder replay_order = ReplayOrder::Prioritized;
  /// Share of its TD error by which a replayed backup moves V(x), (0, 1].
  double replay_step = 0.5;
  /// Transitions with |TD error| at most this are not backed up. > 0.
  double replay_threshold = 1e-3;
  /// The replay memory keeps one transition per lattice cell and this many
  /// directions of the move (replay_memory.hpp). [1, 256].
  int replay_directions = 16;
  /// Prioritized replay's batch: 1 backs up one transition at a time, each
  /// from fresh values; more pops that many (the most urgent) at once and
  /// backs them up in groups by place, each group through one gather, its
  /// targets r + gamma V(x') from one batched kernel call
  /// (prioritized_replay.hpp: the stability argument). [1, 4096].
  int replay_batch = 1;
  /// A replayed backup's target: the transition's own r + gamma V(x'), or
  /// the best of the remembered moves from the same lattice cell
  /// (prioritized_replay.hpp).
  ReplayTarget replay_target = ReplayTarget::Own;
  /// Replay during an epoch too: a phase every this many learning steps,
  /// evaluating replay_budget x that many transitions, the phase after
  /// the epoch the rest (the epoch's budget the same); 0: the phase after
  /// the epoch only. >= 0; > 0 needs replay_budget > 0.
  int replay_interval = 0;
  /// Backups at reflexes (pessimism at walls from the paper's own senses):
  /// at a reflex, V at the point the reflex's ray hit (the robot's position
  /// + robot.sensor_range along the blocked heading) moves this share of
  /// the way down toward r_n + gamma V(the robot's position), where it is
  /// above that (the wall is worth no more than the place the robot
  /// bounced back from). 0: off. [0, 1].
  double reflex_backup = 0.0;
  /// Backward replay of each epoch's own path (Lin 1992): after the epoch,
  /// this many passes from its last learning step back to its first, each
  /// moving V(x_{t-1}) learner.replay_step of the way toward the
  /// lambda-return r_t + gamma ((1 - lambda) V(x_t) + lambda G_t)
  /// (learner.lambda). 0: off. >= 0.
  int path_replay = 0;
};

struct EvalOptions {
  /// Greedy rollouts from this many seeded random free starts.
  int starts = 100;
  /// A rollout succeeds only with a path no longer than
  /// budget_factor * shortest path + budget_extra_steps * R (map units:
  /// budget_factor is a multiple, budget_extra_steps a count of learning steps).
  double budget_factor = 4.0;
  double budget_extra_steps = 10.0;
};

/// The potential field baseline (potential_field.hpp): the robot heads
/// along F = k_a u_T + k_r (1/d - 1/d0) / d^2 grad d (d < d0), u_T the unit
/// vector to the target, d the clearance.
struct PotentialFieldOptions {
  double attractive_gain = 1.0;     ///< k_a
  double repulsive_gain = 0.05;     ///< k_r (map units^2)
  double influence_distance = 0.5;  ///< d0: obstacles farther than this do not push (map units)
};

/// How the greedy search evaluates its candidates (candidate_search.hpp).
/// Speed only: the choices agree with the per-candidate path up to float
/// rounding on near-ties.
struct SearchOptions {
  /// One spatial query for all K candidates, then the batched kernel.
  bool shared_gather = true;
  /// Reuse the gathered set while the robot is within this distance (map
  /// units) of where it was gathered; 0: gather every search. The gather
  /// grows to R + cutoff + margin (more kernel work and a y refresh per
  /// search); whether that pays is measured in bench/RESULTS.md.
  double cache_margin = 0.0;
  /// Candidates x neighbours from which TBB evaluates the candidates in
  /// parallel; 0: never. The default comes from the crossover measured in
  /// bench/RESULTS.md (the default widths stay below it: serial).
  long parallel_threshold = 32768;
};

/// The reverse curriculum of start points (start_curriculum.hpp). GROUND
/// TRUTH: it places starts by their shortest-path distance to the target
/// and judges an epoch by the shortest-path budget, both from the map
/// itself, as a teacher would; a run with it on is not learning from the
/// robot's senses alone, and every table that uses it says so.
struct CurriculumOptions {
  /// Starts near the target first, farther out as epochs succeed.
  bool enabled = false;
  /// The first radius, map units of shortest-path distance to the target.
  double initial_radius = 10.0;
  /// The radius's factor at each step out, > 1.
  double growth = 1.5;
  /// Epochs at one radius before the success rate is judged.
  int window = 10;
  /// Share of a window's epochs that must succeed to step out, (0, 1].
  double success_rate = 0.8;
};

struct OutputOptions {
  /// Points of the value grid along the map's larger side.
  int value_grid_points = 101;
};

/// All parameters. The member initialisers are the `paper` preset;
/// preset_options() applies the departures of the others (the table's).
struct ExperimentOptions {
  std::string preset = "paper";
  /// Learning epochs of a run.
  int epochs = 50;
  /// Seeds the run's generator (Rng).
  std::uint64_t seed = 1;
  MapOptions map;
  NetworkOptions network;
  SensorOptions sensor;
  RobotOptions robot;
  LearnerOptions learner;
  EvalOptions eval;
  PotentialFieldOptions potential;
  SearchOptions search;
  CurriculumOptions curriculum;
  OutputOptions output;

  /// R: the radius of the greedy search, the distance of one learning step.
  double search_radius() const { return robot.speed * robot.steps_per_learning_step; }
  /// How far the reachability test of a candidate looks along its direction:
  /// R, or with learner.reflex_free_candidates as far as the robot's sensor
  /// reaches on the way there, max(R, R + robot.sensor_range - robot.speed).
  double candidate_reach() const {
    const double r = search_radius();
    return learner.reflex_free_candidates ? std::max(r, r + robot.sensor_range - robot.speed) : r;
  }
  /// The epoch cap in simulation steps on a map of this diagonal (map
  /// units): max(1, round(learner.max_epoch_length * diagonal / robot.speed)).
  long max_epoch_simulation_steps(double diagonal) const;
};

/// The presets, in the order help texts list them.
inline constexpr const char* kPresetNames[] = {"default", "paper", "model-free", "mapping"};

/// The preset `default` stands for.
inline constexpr const char* kDefaultPreset = "mapping";

/// The named preset (kPresetNames); throws OptionError otherwise. "default"
/// gives kDefaultPreset's options, with preset "default". The presets'
/// values are the parameter table's (parameters.hpp; defined there).
ExperimentOptions preset_options(const std::string& name);

/// Throws OptionError naming the first parameter with an impossible value:
/// each one out of the table's range (in table order), then the rules that
/// relate two parameters.
void validate(const ExperimentOptions& options);

}  // namespace rbfnav
