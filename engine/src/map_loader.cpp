#include "rbfnav/map_loader.hpp"

#include <cstdlib>
#include <filesystem>

#include "rbfnav/error.hpp"

namespace rbfnav {

std::string shipped_maps_dir() {
  if (const char* env = std::getenv("RBFNAV_MAPS_DIR"); env && *env) return env;
  return RBFNAV_DEFAULT_MAPS_DIR;
}

std::string resolve_map_path(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(name_or_path)) return fs::absolute(name_or_path).lexically_normal().string();
  if (name_or_path.find('/') == std::string::npos && fs::path(name_or_path).extension().empty()) {
    const fs::path shipped = fs::path(shipped_maps_dir()) / (name_or_path + ".map");
    if (fs::is_regular_file(shipped)) return fs::absolute(shipped).lexically_normal().string();
    throw InputError(name_or_path, 0,
                     "no such map file, nor a shipped map " + shipped.string());
  }
  throw InputError(name_or_path, 0, "no such map file");
}

MapSpec load_map(const std::string& name_or_path) {
  return load_text_map(resolve_map_path(name_or_path));
}

}  // namespace rbfnav
