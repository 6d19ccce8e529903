// MapSpec: the problem every component works on, a world and its fixed
// target (map_loader.hpp reads one from any map file rbfnav knows).
//
// Thread safety: immutable once built; copies share the world.
#pragma once

#include <memory>
#include <string>

#include "rbfnav/base/geometry.hpp"
#include "rbfnav/world/world.hpp"

namespace rbfnav {

/// A loaded map: the world and the fixed target.
struct MapSpec {
  std::string name;   ///< from the `name` line, else the file's stem
  std::string path;   ///< the file it was read from ("" if parsed from text)
  /// Shared and immutable: copies of a MapSpec share one world.
  std::shared_ptr<const World> world;
  /// Map units.
  Vec2 target;
};

}  // namespace rbfnav
