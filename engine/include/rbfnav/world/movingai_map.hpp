// MovingAI grid benchmarks (https://movingai.com/benchmarks/): the `.map`
// grid and its `.map.scen` scenario file.
//
//   type octile            .map header, in this order or any order before `map`
//   height H
//   width W
//   map
//   H rows of W characters: . G S passable; @ O T W blocked
//
// Coordinates: the file's cell (x, y), x the column and y the row from the
// top, is GridWorld cell (x, y), so its centre is the map point
// ((x + 0.5) s, (y + 0.5) s) for cell size s (one map unit by default): map
// y grows downward, as the file's rows do. Real files differ in ways all
// accepted here: CRLF or LF, no final newline, tabs or spaces.
//
// Thread safety: reentrant; the loaded grid is immutable.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rbfnav/world/grid_world.hpp"

namespace rbfnav {

/// Loads a `.map`. Throws InputError ("FILE:LINE: what") on a bad header,
/// a short or long row, an unknown character or a missing row. cell_size:
/// map units per cell (> 0, else std::invalid_argument); the grid's origin
/// is (0, 0). The caller shares ownership of the returned grid.
std::shared_ptr<const GridWorld> load_movingai_grid(const std::string& path, double cell_size = 1.0);

/// True if the file starts like a MovingAI map (`type ...` on its first line).
bool looks_like_movingai_map(const std::string& path);

/// One scenario line: bucket, map, map size, start, goal, optimal length.
struct ScenarioProblem {
  int bucket = 0;
  std::string map;        ///< as written: a bare name or a path
  /// Cells.
  int map_width = 0;
  int map_height = 0;
  /// Cells (column, row from the top), as GridWorld cells.
  Cell start;
  Cell goal;
  double optimal_length = 0.0;  ///< in cells
  std::string optimal_text;     ///< the length as printed (its digits set the rounding)
  int line = 0;                 ///< line in the file, for messages
};

/// Loads a `.map.scen` (`version 1` or `version 1.0`, then one problem per
/// line, tab- or space-separated). Throws InputError naming the line.
std::vector<ScenarioProblem> load_movingai_scenario(const std::string& path);

/// Throws InputError if a problem does not fit the grid (size, start or
/// goal outside it or blocked).
void check_scenario_against(const std::vector<ScenarioProblem>& problems, const GridWorld& grid,
                            const std::string& scenario_path);

/// `goals` targets (cell centres, map units) from the scenario file at
/// scenario_path: the goals of problems spread evenly over it (its buckets
/// grow with the path length, so they span near and far problems),
/// duplicates dropped. Throws InputError for a bad file, one that does not
/// fit the grid, or one without problems.
std::vector<Vec2> scenario_goal_targets(const std::string& scenario_path, const GridWorld& grid, int goals);

}  // namespace rbfnav
