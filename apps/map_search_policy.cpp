#include "map_search_policy.hpp"

#include <cstdlib>

namespace rbfnav::app {

namespace {

std::string from_environment(const char* name, const char* fallback) {
  if (const char* env = std::getenv(name); env && *env) return env;
  return fallback;
}

}  // namespace

std::vector<std::string> program_map_search_path() {
  return {from_environment("RBFNAV_MAPS_DIR", RBFNAV_DEFAULT_MAPS_DIR),
          from_environment("RBFNAV_SHARED_MAPS_DIR", RBFNAV_DEFAULT_SHARED_MAPS_DIR)};
}

}  // namespace rbfnav::app
