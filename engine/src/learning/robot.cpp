#include "rbfnav/learning/robot.hpp"

#include <numbers>

namespace rbfnav {

Robot::Robot(const RangeSensor& sensor, const RobotOptions& options, Vec2 target, Vec2 start, Trajectory* trajectory)
    : sensor_(sensor),
      o_(options),
      target_(target),
      trajectory_(trajectory),
      turn_(options.reflex_turn_degrees * std::numbers::pi / 180.0),
      pos_(start) {
  stats_.start = start;
  stats_.straight_line = distance(start, target);
}

void Robot::set_heading(double radians) {
  heading_ = radians;
  dir_ = direction(radians);
}

bool Robot::at_target() const { return distance(pos_, target_) <= o_.target_radius; }

void Robot::record() {
  if (trajectory_) trajectory_->push_back(pos_);
}

double Robot::clearance_at_least(double need) {
  if (free_lb_ < need + kMargin) {
    free_lb_ = sensor_.proximity_lower_bound(pos_);
    if (free_lb_ < need + kMargin) free_lb_ = sensor_.proximity(pos_, need);
  }
  return free_lb_;
}

Robot::Step Robot::step(Rng& rng) {
  ++stats_.simulation_steps;
  // The ray ahead, skipped where the proximity bound proves it clear.
  if (clearance_at_least(o_.sensor_range) < o_.sensor_range + kMargin &&
      !sensor_.reaches(pos_, pos_ + o_.sensor_range * dir_)) {
    reflex_direction_ = dir_;
    set_heading(heading_ + (rng.coin() ? turn_ : -turn_));
    straight_left_ = o_.reflex_straight_steps;
    ++stats_.reflexes;
    record();
    return Step::Reflex;
  }
  pos_ = pos_ + o_.speed * dir_;
  free_lb_ -= o_.speed;
  stats_.path_length += o_.speed;
  if (at_target()) {
    stats_.reached = true;
    return Step::Reached;
  }
  return Step::Moved;
}

}  // namespace rbfnav
