// The paper's task as a step-by-step environment, for agents outside
// rbfnav (the Python NavigationEnv wraps it): the same robot (robot.hpp),
// sensor, rewards and episode limits as a learning epoch, with the choice of
// heading at each learning step left to the caller.
//
// An action is a heading (radians). The robot then drives as the learner's
// robot does between two learning steps: robot.steps_per_learning_step
// moves, or, after a reflex, to the end of its straight run; it stops early
// on reaching the target or the episode's limit. The reward is the
// learner's: r_p (learner.reward_target) on reaching the target, else r_n
// (learner.reward_obstacle) if a reflex fired or the proximity reading is
// below robot.reward_radius, else 0. An episode ends (terminated) at the
// target, and is cut off (truncated) after the epoch's simulation-step
// limit, learner.max_epoch_length map diagonals of driving.
//
// What an agent observes is what the robot senses: its position and
// heading (the robot knows where it is, as the paper's does) and one scan
// of the range sensor (sensor.beams rays, each up to sensor.range). Starts
// are drawn as training draws them (learner.start_clearance,
// learner.start_min_distance, joined to the target: the environment's
// ground truth, as in training).
//
// Thread safety: one environment per thread (it holds the episode's state).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "rbfnav/base/rng.hpp"
#include "rbfnav/learning/episode.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/learning/robot.hpp"
#include "rbfnav/world/map_spec.hpp"
#include "rbfnav/world/range_sensor.hpp"

namespace rbfnav {

/// What one action did.
struct EnvironmentStep {
  double reward = 0.0;
  bool terminated = false;  ///< reached the target
  bool truncated = false;   ///< the episode's simulation-step limit
  int reflexes = 0;         ///< reflexes during the step
  long simulation_steps = 0;  ///< during the step
};

class NavigationEnvironment {
 public:
  /// options must have passed validate(); the run's form for the map is
  /// taken (options_for_map). Keeps the map (sharing its world).
  NavigationEnvironment(MapSpec map, const ExperimentOptions& options);
  NavigationEnvironment(const NavigationEnvironment&) = delete;
  NavigationEnvironment& operator=(const NavigationEnvironment&) = delete;

  /// Restarts the generator (start draws and reflex sides) from `seed`.
  void seed(std::uint64_t seed);
  /// A new episode from a start drawn as training draws it, heading 0.
  /// Throws std::runtime_error if none can be drawn.
  void reset();
  /// A new episode from `start` (map units; std::invalid_argument if it is
  /// blocked), heading 0.
  void reset_at(Vec2 start);
  /// One learning step along `heading` (radians). std::logic_error before
  /// reset() or after the episode ended.
  EnvironmentStep step(double heading);
  /// The heading of candidate k of the learner's greedy search: 2 pi k / K,
  /// K = learner.candidates (the discrete actions).
  int candidates() const { return options_.learner.candidates; }
  double candidate_heading(int k) const;

  /// One scan from the robot's position into `ranges` (sensor.beams values).
  void scan(std::span<double> ranges) const;
  int beams() const { return sensor_.beams(); }
  Vec2 position() const { return robot_->position(); }
  double heading() const { return robot_->heading(); }
  bool done() const { return done_; }
  /// The episode so far (learning steps are the actions taken).
  const EpisodeStats& stats() const { return robot_->stats(); }
  const MapSpec& map() const { return map_; }
  const ExperimentOptions& options() const { return options_; }
  long max_simulation_steps() const { return max_steps_; }

 private:
  MapSpec map_;
  ExperimentOptions options_;
  RangeSensor sensor_;
  Rng rng_;
  long max_steps_;
  std::optional<Robot> robot_;
  bool done_ = true;
  mutable std::vector<double> scan_;
};

}  // namespace rbfnav
