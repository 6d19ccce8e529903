// A finished run's output folder read back (what `rbfnav train` wrote:
// experiment.hpp lists the files), for figures and reports.
//
// Thread safety: the functions are reentrant (no shared state); a
// RunOutputs is an immutable value once loaded.
#pragma once

#include <string>
#include <vector>

#include "rbfnav/experiment/experiment_config.hpp"
#include "rbfnav/base/geometry.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {

/// One row of metrics.csv.
struct EpochMetrics {
  int epoch = 0;
  long learning_steps = 0;
  long simulation_steps = 0;
  double path_length = 0.0;  ///< map units
  long reflexes = 0;
  long escapes = 0;
  bool reached = false;
  Vec2 start;
  double straight_line = 0.0;  ///< start to target, map units
};

/// One recorded epoch's path (trajectories.csv), start first.
struct RecordedPath {
  int epoch = 0;
  std::vector<Vec2> points;
};

/// V on a regular grid (value_before.csv, value_after.csv): nx * ny values,
/// row j (y = y0 + j * dy) after row j - 1, x fastest.
struct ValueGrid {
  int nx = 0, ny = 0;
  Vec2 origin;            ///< the first node
  double dx = 0.0, dy = 0.0;
  std::vector<double> v;  ///< v[j * nx + i] at origin + (i dx, j dy)
  double at(int i, int j) const { return v[static_cast<std::size_t>(j) * nx + i]; }
};

struct RunOutputs {
  std::string dir;
  ExperimentConfig config;  ///< config.yaml
  MapSpec map;              ///< the map config.yaml names, loaded
  std::vector<EpochMetrics> metrics;
  std::vector<RecordedPath> paths;  ///< by epoch
  ValueGrid value_before, value_after;
};

/// Reads metrics.csv. Throws InputError naming the file and line.
std::vector<EpochMetrics> read_metrics_csv(const std::string& path);
/// Reads trajectories.csv ("epoch,point,x,y").
std::vector<RecordedPath> read_trajectories_csv(const std::string& path);
/// Reads a value grid ("x,y,v", x fastest, rows of equal length).
ValueGrid read_value_grid_csv(const std::string& path);

/// Reads every file of a finished run's folder and loads its map. Throws
/// InputError if the folder is not a finished run or a file is malformed.
RunOutputs load_run_outputs(const std::string& dir);

}  // namespace rbfnav
