// The paper's robot body (section 3), one type for every controller that
// steers it (the learner's greedy search on V, the potential field, D* Lite):
// it moves at constant speed (robot.speed) along its heading, one simulation
// step at a time. Before every step its reflex reads the range sensor's ray
// ahead (robot.sensor_range): where the ray stops short it does not move but
// turns robot.reflex_turn_degrees left or right at random, then goes straight
// for robot.reflex_straight_steps steps (the controller counts them off with
// count_straight_step(), where its own order of events has them). The target
// is reached within robot.target_radius.
//
// What it knows: only the RangeSensor's readings (the reflex's ray and the
// proximity bound that lets it skip a ray the bound proves clear: the same
// reading). It keeps the episode's figures (simulation steps, path length,
// reflexes) in stats(); the controller adds its own (learning steps,
// escapes). trajectory: the controller records where it wants a point; a
// reflex records one itself.
//
// Thread safety: one episode's state; distinct Robots may share a sensor.
#pragma once

#include "rbfnav/base/geometry.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/learning/episode.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/world/range_sensor.hpp"

namespace rbfnav {

class Robot {
 public:
  /// What one simulation step did.
  enum class Step {
    Reflex,   ///< the ray ahead stopped short: turned, did not move
    Moved,    ///< moved robot.speed along the heading
    Reached,  ///< moved, and is now within robot.target_radius of the target
  };

  /// At `start` with heading 0; stats() has its start and straight line.
  /// sensor and trajectory (null: none) must outlive the Robot.
  Robot(const RangeSensor& sensor, const RobotOptions& options, Vec2 target, Vec2 start, Trajectory* trajectory);

  /// One simulation step (counted in stats()): the reflex, or a move.
  /// rng draws the reflex's side.
  Step step(Rng& rng);

  Vec2 position() const { return pos_; }
  double heading() const { return heading_; }
  void set_heading(double radians);
  /// Within robot.target_radius of the target.
  bool at_target() const;
  /// Appends the position to the trajectory (if any).
  void record();

  /// Straight steps after a reflex are left.
  bool going_straight() const { return straight_left_ > 0; }
  /// Counts one straight step off; true when that was the last.
  bool count_straight_step() { return --straight_left_ == 0; }

  /// A lower bound on the sensor's proximity reading here, at least `need`
  /// where the reading is (need <= sensor.range): the bound carried along
  /// the path, read again (exactly, unless the sensor's cheap bound already
  /// reaches `need`) only where it falls below `need`.
  double clearance_at_least(double need);
  /// The proximity reading is below robot.reward_radius: what, with a
  /// reflex, earns r_n.
  bool near_obstacle() { return clearance_at_least(o_.reward_radius) < o_.reward_radius; }

  /// The direction the last reflex's ray looked along (before its turn).
  Vec2 reflex_direction() const { return reflex_direction_; }

  EpisodeStats& stats() { return stats_; }
  const EpisodeStats& stats() const { return stats_; }

 private:
  // Rounding slack of the clearance bound (map units).
  static constexpr double kMargin = 1e-9;

  const RangeSensor& sensor_;
  const RobotOptions& o_;
  Vec2 target_;
  Trajectory* trajectory_;
  double turn_;  // robot.reflex_turn_degrees in radians
  EpisodeStats stats_;
  Vec2 pos_;
  double heading_ = 0.0;
  Vec2 dir_{1.0, 0.0};  // direction(heading_)
  Vec2 reflex_direction_{1.0, 0.0};
  double free_lb_ = 0.0;  // lower bound on the proximity reading at pos_
  int straight_left_ = 0;
};

}  // namespace rbfnav
