// Finds and loads a map by file name or by short name. The learner never
// sees the format: every loader returns a MapSpec.
#pragma once

#include <string>

#include "rbfnav/text_map.hpp"

namespace rbfnav {

/// The folder of rbfnav's shipped maps: $RBFNAV_MAPS_DIR if set, else the
/// repository's maps/ (fixed at build time).
std::string shipped_maps_dir();

/// A file path as given if it exists; else a short name ("env1") as
/// shipped_maps_dir()/NAME.map. Throws InputError if neither exists.
std::string resolve_map_path(const std::string& name_or_path);

/// Loads the map that resolve_map_path() names.
MapSpec load_map(const std::string& name_or_path);

}  // namespace rbfnav
