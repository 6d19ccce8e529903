#include "rbfnav/learning/scan_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rbfnav/base/error.hpp"
#include "rbfnav/base/csv_format.hpp"

namespace rbfnav {

ScanSchedule::ScanSchedule(const Box& bounds, double spacing) : lo_(bounds.lo), spacing_(spacing) {
  const double nx = std::max(1.0, std::ceil(bounds.width() / spacing)),
               ny = std::max(1.0, std::ceil(bounds.height() / spacing));
  if (!(nx * ny < 4.0e9))
    throw OptionError("sensor.scan_spacing", format_double(spacing) + " gives " + format_double(nx * ny) +
                                                 " squares on this map, more than 4e9");
  nx_ = static_cast<std::uint32_t>(nx);
  ny_ = static_cast<std::uint32_t>(ny);
  visited_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
}

bool ScanSchedule::first_visit(Vec2 p) {
  const double u = std::floor((p.x - lo_.x) / spacing_), v = std::floor((p.y - lo_.y) / spacing_);
  if (!(u >= 0 && v >= 0 && u < nx_ && v < ny_)) return false;
  std::uint8_t& seen = visited_[static_cast<std::size_t>(v) * nx_ + static_cast<std::size_t>(u)];
  if (seen) return false;
  seen = 1;
  return true;
}

void ScanSchedule::clear() { std::fill(visited_.begin(), visited_.end(), 0); }

}  // namespace rbfnav
