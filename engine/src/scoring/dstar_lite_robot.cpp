#include "rbfnav/scoring/dstar_lite_robot.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rbfnav/base/error.hpp"
#include "rbfnav/base/grid_walk.hpp"
#include "rbfnav/learning/robot.hpp"

namespace rbfnav {

namespace {

// The obstacle is just past where a ray stopped: a hair along it (in cells),
// so that a stop on a cell's edge blocks the cell beyond.
constexpr double kHair = 1e-7;

std::uint32_t cells_along(double length, double spacing) {
  return static_cast<std::uint32_t>(std::max(1.0, std::ceil(length / spacing)));
}

DStarLite make_dstar(const RangeSensor& sensor, Vec2 target, double spacing) {
  const Box b = sensor.bounds();
  const double nx = std::max(1.0, std::ceil(b.width() / spacing)), ny = std::max(1.0, std::ceil(b.height() / spacing));
  if (nx * ny >= 4.0e9)
    throw OptionError("network.lattice_spacing", std::to_string(spacing) + " gives the D* Lite baseline " +
                                                     std::to_string(static_cast<long long>(nx * ny)) +
                                                     " cells, more than its 4e9");
  const auto ix = static_cast<std::uint32_t>(nx), iy = static_cast<std::uint32_t>(ny);
  const auto gx = static_cast<std::uint32_t>(std::clamp(std::floor((target.x - b.lo.x) / spacing), 0.0, nx - 1));
  const auto gy = static_cast<std::uint32_t>(std::clamp(std::floor((target.y - b.lo.y) / spacing), 0.0, ny - 1));
  return DStarLite(ix, iy, gy * ix + gx);
}

}  // namespace

DStarLiteOptions DStarLiteOptions::from(const ExperimentOptions& options) {
  return {options.robot, options.network.lattice_spacing, options.sensor.scan_spacing};
}

DStarLiteRobot::DStarLiteRobot(const RangeSensor& sensor, Vec2 target, const DStarLiteOptions& options)
    : sensor_(&sensor),
      target_(target),
      robot_(options.robot),
      origin_{sensor.bounds().lo.x + 0.5 * options.grid_spacing, sensor.bounds().lo.y + 0.5 * options.grid_spacing},
      spacing_(options.grid_spacing),
      steps_per_decision_(options.robot.steps_per_learning_step),
      dstar_(make_dstar(sensor, target, options.grid_spacing)),
      scans_(sensor.bounds(), options.scan_spacing) {
  nx_ = dstar_.nx();
  ny_ = dstar_.ny();
}

std::int64_t DStarLiteRobot::cell_of(Vec2 p) const {
  const double u = std::floor((p.x - origin_.x) / spacing_ + 0.5), v = std::floor((p.y - origin_.y) / spacing_ + 0.5);
  if (!(u >= 0 && v >= 0 && u < nx_ && v < ny_)) return -1;
  return static_cast<std::int64_t>(v) * nx_ + static_cast<std::int64_t>(u);
}

Vec2 DStarLiteRobot::centre(std::uint32_t cell) const {
  return {origin_.x + spacing_ * (cell % nx_), origin_.y + spacing_ * (cell / nx_)};
}

bool DStarLiteRobot::scan_if_new(Vec2 p) {
  if (!scans_.first_visit(p)) return false;
  ++scan_count_;
  bool blocked = false;
  const double range = sensor_->range();
  rays_ += static_cast<std::size_t>(sensor_->beams());
  if (!sensor_->line_of_sight()) {  // the see-through control: every blocked cell centre out to the range
    for (int k = 0; k < sensor_->beams(); ++k)
      for_each_cell_on_segment(origin_, spacing_, p, p + range * sensor_->beam_direction(k), [&](int i, int j) {
        if (i < 0 || j < 0 || i >= static_cast<int>(nx_) || j >= static_cast<int>(ny_)) return;
        const std::int64_t cell = static_cast<std::int64_t>(j) * nx_ + i;
        if (sensor_->see_through_blocked(centre(static_cast<std::uint32_t>(cell)))) blocked |= block_cell(cell);
      });
    return blocked;
  }
  sensor_->scan(p, scan_);
  for (int k = 0; k < static_cast<int>(scan_.size()); ++k) {
    const double length = scan_[static_cast<std::size_t>(k)];
    if (length < range) blocked |= block_at(p + (length + kHair * spacing_) * sensor_->beam_direction(k));
  }
  return blocked;
}

bool DStarLiteRobot::block_at(Vec2 q) { return block_cell(cell_of(q)); }

bool DStarLiteRobot::block_cell(std::int64_t cell) {
  if (cell < 0 || !dstar_.block(static_cast<std::uint32_t>(cell))) return false;
  ++blocked_cells_;
  return true;
}

bool DStarLiteRobot::line_clear(Vec2 a, Vec2 b) const {
  bool clear = true;
  for_each_cell_on_segment(origin_, spacing_, a, b, [&](int i, int j) {
    if (i >= 0 && j >= 0 && i < static_cast<int>(nx_) && j < static_cast<int>(ny_) &&
        dstar_.blocked(static_cast<std::uint32_t>(j) * nx_ + static_cast<std::uint32_t>(i)))
      clear = false;
  });
  return clear;
}

bool DStarLiteRobot::decide(Vec2 pos, double& heading) {
  const std::int64_t here = cell_of(pos);
  if (here < 0) return false;
  const auto start = static_cast<std::uint32_t>(here);
  Vec2 aim = target_;
  if (start != dstar_.goal()) {
    dstar_.plan(start);
    if (!std::isfinite(dstar_.cost(start))) return false;
    // The farthest cell of the path within the sensor's range that a
    // straight line reaches through no blocked cell; the next one if none.
    const double range = sensor_->range();
    const std::uint32_t most = 4 * cells_along(range, spacing_) + 8;
    std::uint32_t u = start;
    bool found = false;
    for (std::uint32_t n = 0; n < most; ++n) {
      const std::int64_t v = dstar_.next(u);
      if (v < 0) break;
      u = static_cast<std::uint32_t>(v);
      const Vec2 p = u == dstar_.goal() ? target_ : centre(u);
      if (n > 0 && distance(pos, p) > range) break;
      if (!found || line_clear(pos, p)) {
        aim = p;
        found = true;
      }
      if (u == dstar_.goal()) break;
    }
    if (!found) return false;
  }
  const Vec2 d = aim - pos;
  if (norm_sq(d) > 0) heading = std::atan2(d.y, d.x);
  return true;
}

EpisodeStats DStarLiteRobot::run(Vec2 start, const EpisodeLimits& limits, Rng& rng, Trajectory* trajectory) {
  Robot robot(*sensor_, robot_, target_, start, trajectory);
  EpisodeStats& s = robot.stats();
  robot.record();
  s.reached = robot.at_target();
  if (s.reached) return s;
  scan_if_new(start);
  double heading = 0.0;
  if (!decide(start, heading)) {
    robot.record();
    return s;
  }
  robot.set_heading(heading);
  int since_decision = 0;
  while (s.simulation_steps < limits.max_simulation_steps && s.path_length < limits.max_path_length) {
    const Robot::Step step = robot.step(rng);
    const Vec2 pos = robot.position();
    if (step == Robot::Step::Reflex) {
      // The reflex's ray is a reading too: the cell past where it stopped.
      const Vec2 dir = robot.reflex_direction();
      block_at(pos + (sensor_->ray(pos, dir, robot_.sensor_range) + kHair * spacing_) * dir);
      continue;
    }
    if (step == Robot::Step::Reached) break;
    const bool new_walls = scan_if_new(pos);
    const bool due = robot.going_straight() ? robot.count_straight_step()
                                            : new_walls || ++since_decision >= steps_per_decision_;
    if (!due) continue;
    since_decision = 0;
    ++s.learning_steps;
    heading = robot.heading();
    if (!decide(pos, heading)) break;
    robot.set_heading(heading);
    robot.record();
  }
  robot.record();
  return s;
}

}  // namespace rbfnav
