// Learning curves: learning steps per epoch and success against epoch,
// two panels side by side, one line per series. A single run's series is
// its metrics.csv (success as the mean over the last 10 epochs, the raw
// steps faint behind their 10-epoch mean); a sweep's series are its
// parameter combinations' means across seeds with a shaded 95% confidence
// band (summary.csv).
//
// Thread safety: the functions are reentrant.
#pragma once

#include <string>
#include <vector>

#include "rbfnav/figures/figure_layout.hpp"
#include "rbfnav/experiment/run_outputs.hpp"

namespace rbfnav {

struct CurveSeries {
  std::string label;               ///< legend text ("" for a lone run)
  std::vector<double> steps;       ///< learning steps, per epoch
  std::vector<double> steps_band;  ///< 95% CI half-width per epoch (empty: none)
  std::vector<double> steps_raw;   ///< drawn faint behind (empty: none)
  std::vector<double> success;     ///< in [0, 1], per epoch
  std::vector<double> success_band;
};

/// A run's series: steps_raw the steps, steps and success the means over
/// the epochs [e - 9, e].
CurveSeries run_curve_series(const std::vector<EpochMetrics>& metrics);

/// A sweep's series from its summary.csv, one per combination, labelled
/// "key=value, ..." (InputError naming the file and line if malformed).
std::vector<CurveSeries> sweep_curve_series(const std::string& summary_csv);

struct CurvesFigureLayout {
  int width = 0, height = 0;
  PixelFrame steps, success;  ///< data: x epochs, y the quantity
};
CurvesFigureLayout curves_figure_layout(const std::vector<CurveSeries>& series);

/// Writes BASE.png and BASE.svg (atomically); returns their paths.
std::vector<std::string> write_learning_curves(const std::vector<CurveSeries>& series, const std::string& title,
                                               const std::string& base);

/// A sweep folder's figure: DIR2/learning_curves.png/.svg from
/// DIR/summary.csv, titled from DIR/sweep.json (DIR2 = DIR if empty).
std::vector<std::string> write_sweep_figures(const std::string& sweep_dir, const std::string& out_dir);

}  // namespace rbfnav
