// The planner a robotics user would pick for an unknown static map, as a
// baseline beside the learned V: D* Lite (dstar_lite.hpp) on the occupancy
// map the robot's own sensor builds, with the free-space assumption, driving
// the learner's robot (Robot, robot.hpp: same speed, same reflex, same target radius, same
// decision cadence).
//
// Mapping, from the same range sensor as graph planning
// (sensed_graph_planner.hpp): from the first position in each square of
// sensor.scan_spacing it enters (scan_schedule.hpp), the robot scans
// (sensor.beams rays out to sensor.range); the cell
// just past where a ray stopped short of the range is blocked, for good, and
// so is the cell past where the reflex's ray stopped.
// Nothing else is known; unknown cells are free to the planner. The grid:
// squares of side network.lattice_spacing from the map bounds' lower corner
// (on a MovingAI map with lattice spacing 0.5 or 1, the map's own cell
// edges), the cell holding the target never blocked.
//
// Driving: at every decision (every robot.steps_per_learning_step
// simulation steps, at the end of a reflex's straight run, and after a scan
// that blocked a cell) the robot replans from its cell and heads for the
// farthest cell of the planned path, within sensor.range, that a straight
// line reaches through no blocked cell (the target itself once its cell is
// that one). The reflex (robot.sensor_range ahead) and its straight run are
// the learner's. No path known to the target: the robot stops (a failure).
//
// What it keeps: the map (and D* Lite's costs) from one episode to the
// next, so a robot run over the training starts has mapped what the learner
// saw; copy it to evaluate from that map without changing it.
//
// Thread safety: one per robot; copies are independent (they share the
// sensor, which must outlive them).
#pragma once

#include <cstdint>
#include <vector>

#include "rbfnav/scoring/dstar_lite.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/world/range_sensor.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/learning/scan_schedule.hpp"

namespace rbfnav {

/// What the D* Lite robot takes of an experiment's options.
struct DStarLiteOptions {
  // Every field is filled by from(): the values are the parameter table's,
  // not repeated here.
  RobotOptions robot;         ///< the learner's robot
  double grid_spacing = 0;  ///< network.lattice_spacing: its cells are the learner's lattice cells
  double scan_spacing = 0;  ///< sensor.scan_spacing

  static DStarLiteOptions from(const ExperimentOptions& options);
};

class DStarLiteRobot {
 public:
  /// A robot that knows nothing of the map yet, reading `sensor` (kept by
  /// reference), toward `target`. Throws OptionError
  /// (network.lattice_spacing) if the grid would have 2^32 cells or more.
  DStarLiteRobot(const RangeSensor& sensor, Vec2 target, const DStarLiteOptions& options);

  /// One episode from `start` within `limits`, rng drawing the reflex
  /// turns. Fills the learner's statistics (learning_steps counts
  /// decisions). trajectory: appended to if not null (start, every decision
  /// and reflex, end: the robot moves straight between them). The robot
  /// keeps what it sensed.
  EpisodeStats run(Vec2 start, const EpisodeLimits& limits, Rng& rng, Trajectory* trajectory = nullptr);

  /// Cells blocked so far, scans and rays cast, D* Lite expansions.
  std::size_t blocked_cells() const { return blocked_cells_; }
  std::size_t scans() const { return scan_count_; }
  std::size_t rays() const { return rays_; }
  std::uint64_t expansions() const { return dstar_.expansions(); }
  /// The planner and its grid (cell (i, j): the square of side
  /// network.lattice_spacing at the bounds' lower corner + spacing * (i, j)).
  const DStarLite& planner() const { return dstar_; }

 private:
  std::int64_t cell_of(Vec2 p) const;  // -1 off the grid
  Vec2 centre(std::uint32_t cell) const;
  bool scan_if_new(Vec2 p);  // scans from p if the schedule says so; true if it blocked a cell
  bool block_at(Vec2 q);  // blocks q's cell (if on the grid); true if newly
  bool block_cell(std::int64_t cell);  // the same for a cell (-1: none)
  bool line_clear(Vec2 a, Vec2 b) const;  // no blocked cell on [a, b]
  bool decide(Vec2 pos, double& heading);  // false: no path known

  const RangeSensor* sensor_;  // a pointer: copies stay assignable
  Vec2 target_;
  RobotOptions robot_;
  Vec2 origin_;  // centre of cell 0
  double spacing_;
  int steps_per_decision_;
  std::uint32_t nx_ = 0, ny_ = 0;
  DStarLite dstar_;
  ScanSchedule scans_;
  std::vector<double> scan_;
  std::size_t blocked_cells_ = 0, scan_count_ = 0, rays_ = 0;
};

}  // namespace rbfnav
