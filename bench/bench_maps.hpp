// Maps for the benchmarks: square open rooms of a given neuron count, with a
// few obstacles scaled to the room, so that every size has the same shape.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "rbfnav/text_map.hpp"

namespace rbfnav::bench {

/// A room of side s = round(sqrt(neurons)) - 1 map units (so a lattice of
/// spacing 1 has about `neurons` centres), target at (0.85 s, 0.5 s); with
/// obstacles, a wall and two discs between most starts and the target.
inline MapSpec room_map(long neurons, bool obstacles = true) {
  const double s = std::round(std::sqrt(static_cast<double>(neurons))) - 1.0;
  std::ostringstream text;
  text << "name room" << neurons << "\nbounds 0 0 " << s << ' ' << s << "\ntarget " << 0.85 * s << ' '
       << 0.5 * s << "\n";
  if (obstacles)
    text << "rect " << 0.6 * s << ' ' << 0.25 * s << ' ' << 0.65 * s << ' ' << 0.75 * s << "\ncircle "
         << 0.3 * s << ' ' << 0.3 * s << ' ' << 0.08 * s << "\ncircle " << 0.3 * s << ' ' << 0.7 * s << ' '
         << 0.08 * s << "\n";
  return parse_text_map(text.str(), "room" + std::to_string(neurons));
}

}  // namespace rbfnav::bench
