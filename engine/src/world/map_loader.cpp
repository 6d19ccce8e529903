#include "rbfnav/world/map_loader.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <mutex>
#include <utility>
#include <vector>

#include "rbfnav/base/error.hpp"
#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/world/movingai_map.hpp"
#include "rbfnav/world/ros_map.hpp"
#include "rbfnav/base/csv_format.hpp"

namespace rbfnav {

namespace {

std::mutex search_path_mutex;
std::vector<std::string> search_path;  // guarded by search_path_mutex

}  // namespace

void set_map_search_path(std::vector<std::string> folders) {
  const std::lock_guard<std::mutex> lock(search_path_mutex);
  search_path = std::move(folders);
}

std::vector<std::string> map_search_path() {
  const std::lock_guard<std::mutex> lock(search_path_mutex);
  return search_path;
}

std::string resolve_map_path(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(name_or_path)) return fs::absolute(name_or_path).lexically_normal().string();
  if (name_or_path.find('/') == std::string::npos && fs::path(name_or_path).extension().empty()) {
    const std::vector<std::string> folders = map_search_path();
    std::string searched;
    for (const std::string& folder : folders) {
      const fs::path candidates[] = {fs::path(folder) / (name_or_path + ".map"),
                                     fs::path(folder) / "movingai" / (name_or_path + ".map"),
                                     fs::path(folder) / "ros" / (name_or_path + ".yaml")};
      for (const fs::path& c : candidates)
        if (fs::is_regular_file(c)) return fs::absolute(c).lexically_normal().string();
      searched += (searched.empty() ? "" : ", ") + folder;
    }
    if (folders.empty()) throw InputError(name_or_path, 0, "no such map file (and no map search path is set)");
    throw InputError(name_or_path, 0,
                     "no such map file, nor a map of that name (NAME.map, movingai/NAME.map, ros/NAME.yaml) in " +
                         searched);
  }
  throw InputError(name_or_path, 0, "no such map file");
}

Vec2 default_grid_target(const GridWorld& grid) {
  std::vector<std::size_t> size;
  for (int j = 0; j < grid.height(); ++j)
    for (int i = 0; i < grid.width(); ++i) {
      const std::int32_t c = grid.component({i, j});
      if (c < 0) continue;
      if (static_cast<std::size_t>(c) >= size.size()) size.resize(c + 1, 0);
      ++size[c];
    }
  if (size.empty()) throw std::invalid_argument("the grid has no free cell");
  const auto largest = static_cast<std::int32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  const double ci = 0.5 * (grid.width() - 1), cj = 0.5 * (grid.height() - 1);
  double best = std::numeric_limits<double>::infinity();
  Cell pick;
  for (int j = 0; j < grid.height(); ++j)
    for (int i = 0; i < grid.width(); ++i) {
      if (grid.component({i, j}) != largest) continue;
      const double d = (i - ci) * (i - ci) + (j - cj) * (j - cj);
      if (d < best) {
        best = d;
        pick = {i, j};
      }
    }
  return grid.cell_centre(pick);
}

MapSpec load_map(const std::string& name_or_path, const MapOptions& options) {
  namespace fs = std::filesystem;
  const std::string path = resolve_map_path(name_or_path);
  const std::string ext = fs::path(path).extension().string();
  MapSpec spec;
  if (ext == ".yaml" || ext == ".yml" || looks_like_movingai_map(path)) {
    const bool ros = ext == ".yaml" || ext == ".yml";
    std::shared_ptr<const GridWorld> grid =
        ros ? load_ros_map(path) : load_movingai_grid(path, options.movingai_cell_size);
    if (grid->free_cells() == 0) throw InputError(path, 0, "the map has no free cell");
    spec.name = fs::path(path).stem().string();
    spec.path = path;
    spec.target = default_grid_target(*grid);
    spec.world = std::move(grid);
  } else {
    spec = load_text_map(path);
  }
  if (const auto t = parse_target_option(options.target)) {
    if (spec.world->blocked(*t))
      throw OptionError("map.target", "(" + format_double(t->x) + ", " + format_double(t->y) + ") is blocked in " + path);
    spec.target = *t;
  }
  return spec;
}

}  // namespace rbfnav
