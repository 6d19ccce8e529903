// How a map file is read: the `map.*` parameters (parameters.hpp lists them).
#pragma once

#include <optional>
#include <string>

#include "rbfnav/base/geometry.hpp"

namespace rbfnav {

/// How a map file is read (map_loader.hpp).
struct MapOptions {
  /// The fixed target: "auto" (a text map's `target` line; a grid map's free
  /// cell nearest its centre within its largest free region) or "X,Y" in
  /// map units.
  std::string target = "auto";
  /// Side of one MovingAI cell in map units (ROS maps take their YAML's
  /// resolution).
  double movingai_cell_size = 1.0;
};

/// The point of a map.target of the form "X,Y"; nullopt for "auto". Throws
/// OptionError (key map.target) for anything else.
std::optional<Vec2> parse_target_option(const std::string& text);

}  // namespace rbfnav
