// Finds and loads a map by file name or by short name, whatever its format:
// rbfnav's text maps (text_map.hpp), MovingAI grids (movingai_map.hpp) and
// ROS map_server YAML + image (ros_map.hpp). The learner never sees the
// format: every loader returns a MapSpec.
//
// Thread safety: reentrant; a loaded MapSpec is immutable and may be shared by any
// number of threads and runs.
#pragma once

#include <string>
#include <vector>

#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/world/map_options.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {

/// The folders where resolve_map_path() looks up a short map name, in order.
/// Empty unless a program sets it: where maps live is the program's policy,
/// not the library's (the rbfnav program: its shipped maps/, then the
/// team's benchmark maps; apps/map_search_policy.cpp). Thread safety: both
/// functions may be called from any thread; a load sees the path as it was
/// when it began.
void set_map_search_path(std::vector<std::string> folders);
std::vector<std::string> map_search_path();

/// A file path as given if it exists; else a short name (no '/' and no
/// extension) as FOLDER/NAME.map, FOLDER/movingai/NAME.map or
/// FOLDER/ros/NAME.yaml for each folder of map_search_path() in turn, the
/// first that exists, as an absolute, normalized path. Throws InputError
/// if none does.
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
