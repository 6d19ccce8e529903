// Every test program finds short map names (`env1`, `lak303d`) as the rbfnav
// program does: the repository's maps/, then the team's benchmark maps. The
// library itself looks nowhere (map_loader.hpp); this sets the path before
// main.
#include "rbfnav/world/map_loader.hpp"

namespace {

const bool search_path_set = [] {
  rbfnav::set_map_search_path({RBFNAV_TEST_MAPS_DIR, RBFNAV_SHARED_MAPS_DIR});
  return true;
}();

}  // namespace
