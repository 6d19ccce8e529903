// Where the robot scans from (range_sensor.hpp's scans, for graph planning
// and the D* Lite baseline alike): from the first position it has in each
// square of side sensor.scan_spacing, squares laid from the map bounds'
// lower corner. With the default 1 (R, one learning step's travel) a robot
// crossing open space scans about once per learning step; its scans reach
// sensor.range (4) around, so each point it passes is seen from several.
//
// Thread safety: one per robot.
#pragma once

#include <cstdint>
#include <vector>

#include "rbfnav/base/geometry.hpp"

namespace rbfnav {

class ScanSchedule {
 public:
  /// Squares of side `spacing` over `bounds`. Throws OptionError
  /// (sensor.scan_spacing) if that makes 4e9 squares or more.
  ScanSchedule(const Box& bounds, double spacing);

  /// True the first time a position in p's square is given (the robot scans
  /// from p), false after and off the bounds.
  bool first_visit(Vec2 p);
  /// Forgets every visit.
  void clear();

 private:
  Vec2 lo_;
  double spacing_;
  std::uint32_t nx_, ny_;
  std::vector<std::uint8_t> visited_;
};

}  // namespace rbfnav
