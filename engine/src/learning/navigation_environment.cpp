#include "rbfnav/learning/navigation_environment.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "rbfnav/learning/learner.hpp"

namespace rbfnav {

NavigationEnvironment::NavigationEnvironment(MapSpec map, const ExperimentOptions& options)
    : map_(std::move(map)),
      options_(options_for_map(options, map_)),
      sensor_(map_.world, options_.sensor),
      rng_(options_.seed),
      max_steps_(options_.max_epoch_simulation_steps(std::hypot(sensor_.bounds().width(), sensor_.bounds().height()))),
      scan_() {}

void NavigationEnvironment::seed(std::uint64_t seed) { rng_ = Rng(seed); }

void NavigationEnvironment::reset() {
  const LearnerOptions& l = options_.learner;
  reset_at(map_.world->sample_free(rng_, l.start_clearance, map_.target, l.start_min_distance));
}

void NavigationEnvironment::reset_at(Vec2 start) {
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || map_.world->blocked(start))
    throw std::invalid_argument("the start (" + std::to_string(start.x) + ", " + std::to_string(start.y) +
                                ") is blocked or outside the map");
  robot_.emplace(sensor_, options_.robot, map_.target, start, nullptr);
  done_ = robot_->at_target();
  if (done_) robot_->stats().reached = true;
}

double NavigationEnvironment::candidate_heading(int k) const {
  if (k < 0 || k >= candidates())
    throw std::out_of_range("candidate " + std::to_string(k) + " is not in 0.." + std::to_string(candidates() - 1));
  return 2.0 * std::numbers::pi * k / candidates();
}

EnvironmentStep NavigationEnvironment::step(double heading) {
  if (!robot_) throw std::logic_error("step() before reset()");
  if (done_) throw std::logic_error("step() after the episode ended: reset() first");
  if (!std::isfinite(heading)) throw std::invalid_argument("the heading must be finite");
  Robot& robot = *robot_;
  EpisodeStats& stats = robot.stats();
  const long steps_before = stats.simulation_steps;
  const int reflexes_before = stats.reflexes;
  robot.set_heading(heading);
  EnvironmentStep out;
  bool reflexed = false;
  // The learner's loop between two learning steps (learner.cpp's Episode).
  for (int moves = 0;;) {
    if (stats.simulation_steps >= max_steps_) {
      out.truncated = true;
      break;
    }
    const Robot::Step s = robot.step(rng_);
    if (s == Robot::Step::Reflex) {
      reflexed = true;
      continue;
    }
    if (s == Robot::Step::Reached) {
      out.terminated = true;
      stats.reached = true;
      break;
    }
    if (robot.going_straight()) {
      if (robot.count_straight_step()) break;
      continue;
    }
    if (++moves >= options_.robot.steps_per_learning_step) break;
  }
  ++stats.learning_steps;
  if (out.terminated)
    out.reward = options_.learner.reward_target;
  else if (reflexed || robot.near_obstacle())
    out.reward = options_.learner.reward_obstacle;
  out.reflexes = stats.reflexes - reflexes_before;
  out.simulation_steps = stats.simulation_steps - steps_before;
  done_ = out.terminated || out.truncated;
  return out;
}

void NavigationEnvironment::scan(std::span<double> ranges) const {
  if (!robot_) throw std::logic_error("scan() before reset()");
  if (ranges.size() != static_cast<std::size_t>(sensor_.beams()))
    throw std::invalid_argument("scan() needs " + std::to_string(sensor_.beams()) + " values");
  sensor_.scan(robot_->position(), scan_);
  std::copy(scan_.begin(), scan_.end(), ranges.begin());
}

}  // namespace rbfnav
