// Where the rbfnav program finds a map given by short name (`--map env1`):
// the program's policy, handed to the library's set_map_search_path().
#pragma once

#include <string>
#include <vector>

namespace rbfnav::app {

/// $RBFNAV_MAPS_DIR if set, else the repository's maps/ (fixed at build
/// time); then $RBFNAV_SHARED_MAPS_DIR if set, else the CMake cache
/// variable RBFNAV_SHARED_MAPS_DIR (default: ../shared/maps beside the
/// checkout), which holds movingai/ and ros/.
std::vector<std::string> program_map_search_path();

}  // namespace rbfnav::app
