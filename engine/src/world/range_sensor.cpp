#include "rbfnav/world/range_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rbfnav {

namespace {
// Rounding slack of the range checks (map units, relative to the range).
constexpr double kSlack = 1e-9;
}  // namespace

RangeSensor::RangeSensor(std::shared_ptr<const World> world, const SensorOptions& options)
    : world_(std::move(world)), line_of_sight_(options.line_of_sight), range_(options.range), bounds_(world_->bounds()) {
  beam_dirs_.reserve(static_cast<std::size_t>(options.beams));
  for (int k = 0; k < options.beams; ++k) beam_dirs_.push_back(direction(2.0 * std::numbers::pi * k / options.beams));
}

double RangeSensor::ray(Vec2 p, Vec2 dir, double max) const {
  return world_->ray_length(p, dir, std::min(max, range_));
}

bool RangeSensor::reaches(Vec2 p, Vec2 q) const {
  if (distance(p, q) > range_ * (1.0 + kSlack))
    throw std::logic_error("range sensor: a ray of " + std::to_string(distance(p, q)) + " beyond its range " +
                           std::to_string(range_));
  return world_->segment_free(p, q);
}

double RangeSensor::proximity(Vec2 p, double reach) const {
  if (reach > range_ * (1.0 + kSlack))
    throw std::logic_error("range sensor: a proximity reading of " + std::to_string(reach) + " beyond its range " +
                           std::to_string(range_));
  return std::min(world_->clearance(p), range_);
}

double RangeSensor::proximity_lower_bound(Vec2 p) const {
  return std::min(world_->clearance_lower_bound(p), range_);
}

bool RangeSensor::see_through_blocked(Vec2 p) const {
  if (line_of_sight_) throw std::logic_error("range sensor: a see-through reading with sensor.line_of_sight on");
  return world_->blocked(p);
}

void RangeSensor::scan(Vec2 p, std::vector<double>& lengths) const {
  lengths.resize(beam_dirs_.size());
  world_->ray_lengths(p, beam_dirs_, range_, lengths);
}

}  // namespace rbfnav
