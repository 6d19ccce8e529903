// Finds and loads a map by file name or by short name, whatever its format:
// rbfnav's text maps (text_map.hpp), MovingAI grids (movingai_map.hpp) and
// ROS map_server YAML + image (ros_map.hpp). The learner never sees the
// format: every loader returns a MapSpec.
//
// Thread safety: reentrant; a loaded MapSpec is immutable and may be shared by any
// number of threads and runs.
#pragma once

#include <string>

#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/world/map_options.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {

/// The folder of rbfnav's shipped maps: $RBFNAV_MAPS_DIR if set, else the
/// repository's maps/ (fixed at build time).
std::string shipped_maps_dir();

/// The folder of the team's benchmark maps (movingai/, ros/):
/// $RBFNAV_SHARED_MAPS_DIR if set, else the CMake cache variable
/// RBFNAV_SHARED_MAPS_DIR (default: ../shared/maps beside the checkout).
std::string shared_maps_dir();

/// A file path as given if it exists; else a short name as
/// shipped_maps_dir()/NAME.map, shared_maps_dir()/movingai/NAME.map or
/// shared_maps_dir()/ros/NAME.yaml, the first that exists (a short name has
/// no '/' and no extension), as an absolute, normalized path. Throws
/// InputError if none does.
std::string resolve_map_path(const std::string& name_or_path);

/// Loads the map that resolve_map_path() names: `.yaml`/`.yml` as ROS,
/// a file starting with `type` as MovingAI, anything else as a text map.
/// options.target replaces the map's own target (OptionError if blocked);
/// a grid map's own target is the free cell nearest its centre within its
/// largest free region. Throws InputError for a missing or malformed file
/// or a grid with no free cell.
MapSpec load_map(const std::string& name_or_path, const MapOptions& options = {});

/// The default target of a grid map (see load_map): a cell centre, map
/// units. Throws std::invalid_argument if the grid has no free cell.
Vec2 default_grid_target(const GridWorld& grid);

}  // namespace rbfnav
