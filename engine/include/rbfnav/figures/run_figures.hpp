// The figures of a training run, drawn from its output folder
// (run_outputs.hpp), each as PNG and SVG from one drawing code:
//   trajectories.png/.svg    the map (obstacles, target, start) and the
//                            path of each recorded epoch, a panel each
//                            (epochs 0, 10, 20, 50, 100, ... and the last:
//                            the paper's figures 4 to 6)
//   value.png/.svg           V before and after learning as heat maps on one
//                            colour scale, obstacles over them, the last
//                            recorded path on "after" unless turned off
//                            (paper figure 7)
//   learning_curves.png/.svg learning steps and success against epoch
//                            (learning_curves_figure.hpp)
// Sized for a 1920-pixel screen: at most three map panels a row, text of 14
// to 18 pixels. Drawing is deterministic: the same run gives the same bytes.
//
// Thread safety: the functions are reentrant; figures of distinct runs may
// be drawn concurrently.
#pragma once

#include <string>
#include <vector>

#include "rbfnav/figures/figure_layout.hpp"
#include "rbfnav/experiment/run_outputs.hpp"

namespace rbfnav {

/// Where the trajectories figure puts things (pixels).
struct TrajectoryFigureLayout {
  int width = 0, height = 0;
  std::vector<PixelFrame> panels;  ///< one per RunOutputs::paths entry, in order
};
TrajectoryFigureLayout trajectory_figure_layout(const RunOutputs& run);

/// Where the value figure puts things, and its colour scale: V = lo is
/// viridis(0), V = hi viridis(1) (the range of both grids together).
struct ValueFigureLayout {
  int width = 0, height = 0;
  PixelFrame before, after;
  PixelFrame colour_bar;  ///< data box: x in [0, 1], y in [lo, hi]
  double lo = 0.0, hi = 1.0;
};
ValueFigureLayout value_figure_layout(const RunOutputs& run);

/// The colour the value figure gives V = v (at a grid node's pixel).
Rgb value_colour(const ValueFigureLayout& layout, double v);

/// What the figures show beyond the fixed content.
struct RunFigureOptions {
  /// Draw the last recorded path over the "after" heat map.
  bool path_on_value = true;
};

/// The files write_run_figures writes, by name.
std::vector<std::string> run_figure_names();

/// Those of run_figure_names() missing from dir, in that order: a finished
/// run with any missing has not got its figures (`train --resume` draws
/// them).
std::vector<std::string> missing_run_figures(const std::string& dir);

/// Draws the three figures of the run into out_dir (created if needed),
/// each file written atomically; returns the paths written.
std::vector<std::string> write_run_figures(const RunOutputs& run, const std::string& out_dir,
                                           const RunFigureOptions& options = {});

}  // namespace rbfnav
