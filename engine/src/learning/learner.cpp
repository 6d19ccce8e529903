#include "rbfnav/learning/learner.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>

#include "rbfnav/learning/dyna_planner.hpp"
#include "rbfnav/learning/robot.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/learning/sensed_graph_planner.hpp"
#include "rbfnav/world/shortest_path.hpp"
#include "rbfnav/learning/start_curriculum.hpp"
#include "rbfnav/learning/td_update.hpp"
#include "rbfnav/base/csv_format.hpp"

namespace rbfnav {

std::shared_ptr<const NetworkStructure> make_network_structure(const MapSpec& map,
                                                               const ExperimentOptions& options) {
  const NetworkOptions& n = options.network;
  const double neurons = NeuronLayout::lattice_size_for(map.world->bounds(), n.lattice_spacing);
  if (neurons >= NeuronLayout::kMaxLatticeSize)
    throw OptionError("network.lattice_spacing",
                      format_double(n.lattice_spacing) + " gives " + format_double(neurons) + " neurons on " +
                          map.name + ", more than the 4e9 a network can index");
  std::function<bool(Vec2)> keep;
  try {
    if (n.prune_deep_obstacles) {
      // Every query point is within R of free space: a neuron deeper than R +
      // cutoff is outside every truncated sum (and every shared gather).
      const double depth = options.search_radius() + options.search.cache_margin +
                           NetworkStructure::cutoff_for(n.truncation_tolerance, n.lattice_spacing, n.sigma_negative,
                                                        n.sigma_negative * n.positive_width_ratio);
      const World* world = map.world.get();
      keep = [world, depth](Vec2 c) { return world->obstacle_depth_lower_bound(c) <= depth; };
    }
    return std::make_shared<const NetworkStructure>(
        NeuronLayout::lattice_with_target(map.world->bounds(), n.lattice_spacing, map.target, keep),
        n.sigma_negative, n.sigma_negative * n.positive_width_ratio, n.truncation_tolerance, n.index);
  } catch (const std::domain_error& e) {  // no cutoff meets the tolerance (truncation.hpp)
    throw OptionError("network.sigma_negative",
                      format_double(n.sigma_negative) + " (positive widths x" + format_double(n.positive_width_ratio) +
                          ") with network.lattice_spacing " + format_double(n.lattice_spacing) +
                          " and network.truncation_tolerance " + format_double(n.truncation_tolerance) + ": " +
                          e.what());
  }
}

ExperimentOptions options_for_map(ExperimentOptions options, const MapSpec& map) {
  LearnerOptions& l = options.learner;
  if (l.horizon > 0) {
    const Box b = map.world->bounds();
    const double gamma = 1.0 - options.search_radius() / (l.horizon * std::hypot(b.width(), b.height()));
    if (!(gamma >= 0.0))
      throw OptionError("learner.horizon", "gives gamma " + format_double(gamma) + " < 0 on map '" + map.name +
                                               "' (its diagonal is shorter than R / horizon)");
    l.gamma = gamma;
  }
  return options;
}

PrbfNetwork make_initial_network(std::shared_ptr<const NetworkStructure> structure,
                                 const MapSpec& map, const ExperimentOptions& given) {
  const ExperimentOptions options = options_for_map(given, map);
  const NetworkOptions& n = options.network;
  const NeuronLayout& layout = structure->layout();
  std::vector<double> y;
  switch (n.init) {
    case InitRule::Bump: {
      const Box b = map.world->bounds();
      const double sigma_t = n.init_sigma_scale * std::max(b.width(), b.height());
      y = bump_initial_values(layout, map.target, n.init_peak, sigma_t);
      break;
    }
    case InitRule::Optimistic: {
      const double g = options.learner.gamma;
      y = optimistic_initial_values(layout, map.target, options.learner.reward_target / (1.0 - g), g,
                                    options.search_radius() / n.init_detour);
      break;
    }
  }
  return PrbfNetwork(std::move(structure), std::move(y));
}

namespace {

// An epoch's replay phases (learner.replay_budget > 0): with
// learner.replay_interval N > 0 one every N learning steps while the epoch
// runs, each evaluating replay_budget x the learning steps since the last;
// finish(), at the epoch's end, the rest. The epoch's budget is the same
// whatever N (0: the one phase after the epoch).
class ReplayPhases {
 public:
  ReplayPhases(PrioritizedReplay& replay, ReplayMemory& memory, const LearnerOptions& l, Rng& rng)
      : replay_(replay), memory_(memory), l_(l), rng_(rng) {}
  // After a learning step: a phase if one is due.
  void after_learning_step(PrbfNetwork& net, long learning_steps) {
    if (l_.replay_interval > 0 && learning_steps - last_ >= l_.replay_interval) run(net, learning_steps);
  }
  // The phase after the epoch; what every phase did.
  ReplayStats finish(PrbfNetwork& net, long learning_steps) {
    run(net, learning_steps);
    return stats_;
  }

 private:
  void run(PrbfNetwork& net, long learning_steps) {
    const double steps = static_cast<double>(learning_steps - last_);
    const auto budget = static_cast<std::size_t>(std::llround(l_.replay_budget * steps));
    last_ = learning_steps;
    const ReplayStats r = l_.replay_order == ReplayOrder::Uniform ? replay_.run_uniform(net, memory_, budget, rng_)
                                                                  : replay_.run(net, memory_, budget);
    stats_.evaluated += r.evaluated;
    stats_.backups += r.backups;
    ++stats_.phases;
  }

  PrioritizedReplay& replay_;
  ReplayMemory& memory_;
  const LearnerOptions& l_;
  Rng& rng_;
  long last_ = 0;  // learning steps at the last phase
  ReplayStats stats_;
};

// One episode's controller: the learning steps (greedy search, reward, TD
// update), the stuck detector and its escapes, steering the Robot.
class Episode {
 public:
  Episode(PrbfNetwork& net, const RangeSensor& sensor, Vec2 target, const ExperimentOptions& o, bool learn, Rng& rng,
          Vec2 start, Trajectory* trajectory, EvalWorkspace* scratch, MovedNeurons* moved, ReplayMemory* replay,
          LearningPath* steps, ReplayPhases* phases = nullptr)
      : ws_(scratch ? *scratch : own_ws_),
        net_(net),
        sensor_(sensor),
        target_(target),
        o_(o),
        learn_(learn),
        rng_(rng),
        robot_(sensor, o.robot, target, start, trajectory),
        search_(o.learner.candidates, o.search_radius(), o.learner.reachable_candidates, o.search,
                o.candidate_reach()),
        update_(o.learner, moved),
        replay_(replay),
        steps_(steps),
        phases_(phases),
        moved_(moved),
        anchor_(start) {
    ws_.search.network_id = 0;  // a reused workspace's last gather is not this episode's
  }

  EpisodeStats run(const EpisodeLimits& limits) {
    robot_.record();
    if (robot_.at_target()) {
      robot_.stats().reached = true;
      return robot_.stats();
    }
    learning_step(/*first=*/true);
    while (robot_.stats().simulation_steps < limits.max_simulation_steps &&
           robot_.stats().path_length < limits.max_path_length) {
      const Robot::Step step = robot_.step(rng_);
      if (step == Robot::Step::Reflex) {
        reflex_since_learning_ = true;
        if (learn_ && o_.learner.reflex_backup > 0.0) reflex_backup();
        continue;
      }
      if (step == Robot::Step::Reached) {
        if (previous_) td_update(o_.learner.reward_target, net_.value(robot_.position(), ws_), nullptr, true);
        break;
      }
      if (escape_left_ > 0) {  // random escape: no learning until it ends
        if (--escape_left_ == 0) learning_step(/*first=*/true);
        continue;
      }
      if (robot_.going_straight()) {  // after a reflex, learning resumes at its end
        if (robot_.count_straight_step()) learning_step(false);
        continue;
      }
      if (++steps_since_learning_ >= o_.robot.steps_per_learning_step) learning_step(false);
    }
    robot_.record();
    return robot_.stats();
  }

 private:
  struct Previous {
    Vec2 pos;
    std::uint32_t nearest;  // only with UpdateRule::Nearest
    double chosen_value;  // V of the candidate chosen at pos
  };

  // first: a fresh start of the greedy chain (epoch start, end of an escape):
  // choose a direction, no TD update.
  void learning_step(bool first) {
    steps_since_learning_ = 0;
    const Vec2 pos = robot_.position();
    EpisodeStats& stats = robot_.stats();
    CandidateChoice choice = search_.choose(net_, sensor_, pos, ws_, robot_.clearance_at_least(search_.reach()));
    if (!first) {
      ++stats.learning_steps;
      if (previous_) {
        const bool near_obstacle = reflex_since_learning_ || robot_.near_obstacle();
        const double r = near_obstacle ? o_.learner.reward_obstacle : 0.0;
        // The search's gather holds pos's and (unless reflexes took the
        // robot farther than R) prev's cutoff balls: one gather per step.
        const double v_next = o_.learner.bootstrap != BootstrapRule::Position ? previous_->chosen_value
                              : net_.covers(ws_.search, pos)                ? net_.value_in(ws_.search, pos)
                                                                            : net_.value(pos, ws_);
        td_update(r, v_next, &ws_.search);
      }
    }
    reflex_since_learning_ = false;
    if (const std::optional<CandidateChoice> t = target_choice()) choice = *t;
    if (choice.found) robot_.set_heading(choice.heading);
    const bool need_nearest = learn_ && o_.learner.update == UpdateRule::Nearest;
    previous_ = Previous{pos, need_nearest ? net_.nearest(pos) : 0u, choice.value};
    robot_.record();
    if (!first && stats.learning_steps % o_.learner.stuck_check_interval == 0) {
      // Stuck detector: moved too little since the last check -> escape.
      if (distance(pos, anchor_) < o_.learner.stuck_threshold && o_.learner.escape_steps > 0) {
        robot_.set_heading(rng_.uniform(0.0, 2.0 * std::numbers::pi));
        escape_left_ = o_.learner.escape_steps;
        ++stats.escapes;
        stats.escaped_at.push_back(pos);
        previous_.reset();
        update_.reset();
        if (steps_) steps_->breaks.push_back(steps_->transitions.size());  // the chain breaks
      }
      anchor_ = pos;
    }
    // (Last: the phase's changes reach the next step's search; this step's
    // chosen value, which the next TD update may bootstrap from, predates them.)
    if (!first && phases_) phases_->after_learning_step(net_, stats.learning_steps);
  }

  // learner.target_candidate: the target, if within R + the target radius
  // and in the sensor's line of sight. It wins over the circle: a step into
  // it earns V_T, the largest value there is (the planner's Bellman equation
  // counts on that step), though V there, a blend with the neurons around,
  // may be below V on the circle.
  std::optional<CandidateChoice> target_choice() {
    if (!o_.learner.target_candidate) return std::nullopt;
    const Vec2 pos = robot_.position();
    const double d = distance(pos, target_);
    if (d > search_.radius() + o_.robot.target_radius || d <= 0.0 || !sensor_.reaches(pos, target_))
      return std::nullopt;
    const double v = net_.covers(ws_.search, target_) ? net_.value_in(ws_.search, target_) : net_.value(target_, ws_);
    const Vec2 to = target_ - pos;
    const double heading = std::atan2(to.y, to.x);
    return CandidateChoice{true, -1, target_, v, heading < 0.0 ? heading + 2.0 * std::numbers::pi : heading};
  }

  // TD update of V at the previous learning-step position toward
  // reward + gamma * v_next; the transition into the replay memory, if any.
  void td_update(double reward, double v_next, const Neighbourhood* covering = nullptr, bool at_target = false) {
    if (!learn_) return;
    update_.apply(net_, previous_->pos, previous_->nearest, reward, v_next, ws_, covering);
    if (replay_) replay_->add({previous_->pos, robot_.position(), reward, at_target});
    if (steps_) steps_->transitions.push_back({previous_->pos, robot_.position(), reward, at_target});
  }

  // learner.reflex_backup: V where the reflex's ray hit (the robot's
  // position + robot.sensor_range along the blocked heading) moves toward
  // r_n + gamma V(here) where it is above that: the wall is worth no more
  // than the place the robot bounced back from.
  void reflex_backup() {
    const Vec2 here = robot_.position();
    const Vec2 hit = here + o_.robot.sensor_range * robot_.reflex_direction();
    const double target = o_.learner.reward_obstacle + o_.learner.gamma * net_.value(here, hit_ws_);
    const double delta = target - net_.support(hit, hit_ws_);
    if (!(delta < 0.0)) return;
    gradient_step(net_, hit_ws_, o_.learner.reflex_backup * delta, moved_);
  }

  EvalWorkspace own_ws_;  // unless given one (declared first: ws_ may refer to it)
  EvalWorkspace& ws_;
  PrbfNetwork& net_;
  const RangeSensor& sensor_;
  Vec2 target_;
  const ExperimentOptions& o_;
  bool learn_;
  Rng& rng_;
  Robot robot_;
  CandidateSearch search_;
  TdUpdate update_;
  ReplayMemory* replay_;
  LearningPath* steps_;
  ReplayPhases* phases_;  // learner.replay_interval's phases during the episode
  MovedNeurons* moved_;
  EvalWorkspace hit_ws_;  // reflex_backup()'s
  Vec2 anchor_;
  std::optional<Previous> previous_;
  int steps_since_learning_ = 0;
  int escape_left_ = 0;
  bool reflex_since_learning_ = false;
};

}  // namespace

EpisodeStats run_episode(PrbfNetwork& net, const RangeSensor& sensor, Vec2 target, const ExperimentOptions& options,
                         Vec2 start, bool learn, const EpisodeLimits& limits, Rng& rng, Trajectory* trajectory,
                         EvalWorkspace* scratch, MovedNeurons* moved, ReplayMemory* replay,
                         LearningPath* steps) {
  return Episode(net, sensor, target, options, learn, rng, start, trajectory, scratch, moved, replay, steps)
      .run(limits);
}

EpisodeStats run_episode(PrbfNetwork& net, const MapSpec& map, const ExperimentOptions& options,
                         Vec2 start, bool learn, const EpisodeLimits& limits, Rng& rng,
                         Trajectory* trajectory, EvalWorkspace* scratch, MovedNeurons* moved, ReplayMemory* replay) {
  const RangeSensor sensor(map.world, options.sensor);
  return run_episode(net, sensor, map.target, options, start, learn, limits, rng, trajectory, scratch, moved, replay);
}

Learner::Learner(MapSpec map, std::shared_ptr<const NetworkStructure> structure, ExperimentOptions options,
                 std::shared_ptr<const AnyAngleField> field)
    : drop_(std::move(map)),
      options_(options_for_map(std::move(options), drop_)),
      sensor_(drop_.world, options_.sensor),
      target_(drop_.target),
      diagonal_(std::hypot(sensor_.bounds().width(), sensor_.bounds().height())),
      net_(make_initial_network(std::move(structure), drop_, options_)),
      rng_(options_.seed) {
  if (options_.curriculum.enabled) {
    if (!field) field = std::make_shared<const AnyAngleField>(AnyAngleField::for_map(drop_));
    curriculum_ =
        std::make_unique<StartCurriculum>(drop_, StartCurriculumOptions::from(options_), std::move(field));
  }
  if (options_.learner.planning_sweeps > 0)
    planner_ = std::make_unique<DynaPlanner>(sensor_, target_, DynaOptions::from(options_));
  if (options_.learner.replay_budget > 0.0) {
    replay_memory_ = std::make_unique<ReplayMemory>(net_.structure().layout().lattice(), options_.learner.replay_directions);
    replay_ = std::make_unique<PrioritizedReplay>(ReplayOptions::from(options_, target_));
  }
  if (options_.learner.graph_planning) {
    graph_planner_ = std::make_unique<SensedGraphPlanner>(sensor_, target_, net_.shared_structure(),
                                                          GraphPlannerOptions::from(options_));
    // The planner sets back only the neurons the updates moved where every
    // one of them is within the cutoff of an update's position (as its
    // windows assume): the nearest rule, or supports cut at trace_threshold
    // (lambda > 0). Without traces a gradient update moves the whole shared
    // gather a little.
    const LearnerOptions& l = options_.learner;
    if (l.update == UpdateRule::Nearest || l.lambda > 0.0) moved_.reset(net_.size());
  }
}

Learner::~Learner() = default;
Learner::Learner(Learner&&) noexcept = default;
Learner& Learner::operator=(Learner&&) noexcept = default;

void Learner::restore(std::vector<double> y, const std::array<std::uint64_t, 4>& rng_state,
                      const std::optional<CurriculumState>& curriculum) {
  if (curriculum.has_value() != (curriculum_ != nullptr))
    throw std::invalid_argument(curriculum ? "a curriculum state for a run without one"
                                           : "a run with a curriculum needs its state");
  net_ = PrbfNetwork(net_.shared_structure(), std::move(y));
  rng_.set_state(rng_state);
  if (curriculum_) curriculum_->restore(*curriculum);
}

std::optional<CurriculumState> Learner::curriculum_state() const {
  if (!curriculum_) return std::nullopt;
  return curriculum_->state();
}

void Learner::replay_path() {
  // Backward over the epoch's transitions: G, the lambda-return of the
  // transition after, restarts from V(x_t) at the path's end and at every
  // break of the chain.
  const LearnerOptions& l = options_.learner;
  EvalWorkspace& ws = scratch_;
  for (int pass = 0; pass < l.path_replay; ++pass) {
    bool fresh = true;
    double g = 0.0;
    std::size_t breaks = steps_.breaks.size();  // those before it: not passed yet
    for (std::size_t k = steps_.transitions.size(); k-- > 0;) {
      const Transition& t = steps_.transitions[k];
      for (; breaks > 0 && steps_.breaks[breaks - 1] > k; --breaks) fresh = true;  // a break after t
      const double v_to = net_.value(t.to, ws);
      g = t.reward + l.gamma * (fresh ? v_to : (1.0 - l.lambda) * v_to + l.lambda * g);
      fresh = false;
      const double delta = g - net_.support(t.from, ws);
      gradient_step(net_, ws, l.replay_step * delta);
    }
  }
  steps_.clear();
}

EpisodeStats Learner::run_epoch(Trajectory* trajectory) {
  const LearnerOptions& l = options_.learner;
  steps_.clear();
  const Vec2 start = curriculum_ ? curriculum_->draw(rng_)
                                 : drop_.world->sample_free(rng_, l.start_clearance, target_, l.start_min_distance);
  const EpisodeLimits limits{options_.max_epoch_simulation_steps(diagonal_), std::numeric_limits<double>::infinity()};
  path_.clear();
  Trajectory* path = trajectory ? trajectory : (planner_ || graph_planner_) ? &path_ : nullptr;
  const std::size_t first = path ? path->size() : 0;
  MovedNeurons* const moved = moved_.tracking() ? &moved_ : nullptr;
  std::optional<ReplayPhases> phases;
  if (replay_) phases.emplace(*replay_, *replay_memory_, l, rng_);
  const EpisodeStats s = Episode(net_, sensor_, target_, options_, /*learn=*/true, rng_, start, path, &scratch_, moved,
                                 replay_memory_.get(), options_.learner.path_replay > 0 ? &steps_ : nullptr,
                                 phases ? &*phases : nullptr)
                             .run(limits);
  if (curriculum_) curriculum_->record(s);
  if (options_.learner.path_replay > 0) replay_path();
  if (phases) last_replay_ = phases->finish(net_, s.learning_steps);
  if (planner_) {
    planner_->remember({path->begin() + static_cast<std::ptrdiff_t>(first), path->end()}, net_);
    planner_->sweep(net_);
  }
  if (graph_planner_) {
    graph_planner_->sense_and_plan({path->begin() + static_cast<std::ptrdiff_t>(first), path->end()},
                                   s.learning_steps, net_, moved ? &moved_.list() : nullptr);
    moved_.clear();
  }
  return s;
}

std::size_t Learner::finish_training() {
  if (!graph_planner_) return 0;
  if (options_.learner.exploit_final_plan) return graph_planner_->plan_to_exploit(net_);
  if (graph_planner_->changes() == graph_planner_->clock().changes_at_plan) return 0;
  return graph_planner_->plan(net_);
}

std::vector<Vec2> Learner::planning_memory() const { return planner_ ? planner_->memory() : std::vector<Vec2>{}; }

void Learner::restore_planning_memory(std::vector<Vec2> memory) {
  if (planner_) planner_->restore(std::move(memory), net_);
}

std::optional<SensingState> Learner::sensing_state() const {
  if (!graph_planner_) return std::nullopt;
  const SensedGraphPlanner::Clock c = graph_planner_->clock();
  return SensingState{graph_planner_->memory(), c.steps_since_plan, c.changes_at_plan, c.walls_at_plan,
                      graph_planner_->last_plan()};
}

void Learner::restore_sensing_state(const SensingState& state) {
  if (graph_planner_)
    graph_planner_->restore(state.memory, {state.steps_since_plan, state.changes_at_plan, state.walls_at_plan},
                            state.plan_value);
}

std::vector<Vec2> draw_starts(const MapSpec& map, const ExperimentOptions& options, int count,
                              std::uint64_t seed) {
  Rng rng(seed, /*stream=*/1);
  std::vector<Vec2> starts;
  for (int i = 0; i < count; ++i)
    starts.push_back(map.world->sample_free(rng, options.learner.start_clearance, map.target,
                                            options.learner.start_min_distance));
  return starts;
}

}  // namespace rbfnav
