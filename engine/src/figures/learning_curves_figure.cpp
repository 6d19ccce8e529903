#include "rbfnav/figures/learning_curves_figure.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "figures/plot_canvas.hpp"
#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/experiment/sweep.hpp"
#include "rbfnav/base/csv_format.hpp"

namespace rbfnav {

namespace {
constexpr int kWindow = 10;  // epochs of a run's moving means
constexpr double kPlotW = 720, kPlotH = 420, kLeft = 90, kGap = 120, kTop = 80, kLegendRow = 26;

bool labelled(const std::vector<CurveSeries>& series) {
  return std::any_of(series.begin(), series.end(), [](const CurveSeries& s) { return !s.label.empty(); });
}
}  // namespace

CurveSeries run_curve_series(const std::vector<EpochMetrics>& metrics) {
  CurveSeries s;
  double steps = 0.0, reached = 0.0;
  for (std::size_t e = 0; e < metrics.size(); ++e) {
    steps += static_cast<double>(metrics[e].learning_steps);
    reached += metrics[e].reached ? 1.0 : 0.0;
    if (e >= kWindow) {
      steps -= static_cast<double>(metrics[e - kWindow].learning_steps);
      reached -= metrics[e - kWindow].reached ? 1.0 : 0.0;
    }
    const double n = static_cast<double>(std::min<std::size_t>(e + 1, kWindow));
    s.steps_raw.push_back(static_cast<double>(metrics[e].learning_steps));
    s.steps.push_back(steps / n);
    s.success.push_back(reached / n);
  }
  return s;
}

std::vector<CurveSeries> sweep_curve_series(const std::string& summary_csv) {
  std::istringstream in(read_file(summary_csv));
  std::string line;
  if (!std::getline(in, line)) throw InputError(summary_csv, 1, "empty: expected the sweep summary's header");
  const std::vector<std::string> header = split_csv_line(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(summary_csv, 1, "no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t c_combo = column("combination"), c_epoch = column("epoch"), c_seeds = column("seeds");
  const std::size_t c_steps = column("learning_steps_mean"), c_steps_ci = column("learning_steps_ci95");
  const std::size_t c_success = column("success_mean"), c_success_ci = column("success_ci95");
  std::vector<CurveSeries> series;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != header.size())
      throw InputError(summary_csv, number, "expected " + std::to_string(header.size()) + " fields");
    try {
      const std::size_t combo = std::stoul(f[c_combo]);
      if (combo == series.size()) {
        CurveSeries s;
        for (std::size_t k = c_combo + 1; k < c_epoch; ++k)
          s.label += (s.label.empty() ? "" : ", ") + header[k] + "=" + f[k];
        if (s.label.empty()) s.label = "mean of " + f[c_seeds] + " seeds, 95% band";
        series.push_back(std::move(s));
      } else if (combo + 1 != series.size()) {
        throw InputError(summary_csv, number, "combinations out of order");
      }
      CurveSeries& s = series.back();
      if (std::stoul(f[c_epoch]) != s.steps.size()) throw InputError(summary_csv, number, "epochs out of order");
      s.steps.push_back(std::stod(f[c_steps]));
      s.steps_band.push_back(std::stod(f[c_steps_ci]));
      s.success.push_back(std::stod(f[c_success]));
      s.success_band.push_back(std::stod(f[c_success_ci]));
    } catch (const std::logic_error&) {  // stoul / stod
      throw InputError(summary_csv, number, "a field is not a number");
    }
  }
  if (series.empty()) throw InputError(summary_csv, 0, "no rows");
  return series;
}

CurvesFigureLayout curves_figure_layout(const std::vector<CurveSeries>& series) {
  std::size_t epochs = 1;
  double top = 1.0;
  for (const CurveSeries& s : series) {
    epochs = std::max(epochs, s.steps.size());
    for (std::size_t e = 0; e < s.steps.size(); ++e) {
      top = std::max(top, s.steps[e] + (s.steps_band.empty() ? 0.0 : s.steps_band[e]));
      if (!s.steps_raw.empty()) top = std::max(top, s.steps_raw[e]);
    }
  }
  const double last = std::max<double>(1.0, static_cast<double>(epochs - 1));
  CurvesFigureLayout l;
  l.steps = {kLeft, kTop, kPlotW, kPlotH, {{0.0, 0.0}, {last, top * 1.05}}};
  l.success = {kLeft + kPlotW + kGap, kTop, kPlotW, kPlotH, {{0.0, 0.0}, {last, 1.05}}};
  const int legend_rows = labelled(series) ? static_cast<int>(series.size()) : 0;
  l.width = static_cast<int>(2 * kPlotW + kLeft + kGap + 40);
  l.height = static_cast<int>(kTop + kPlotH + 80 + legend_rows * kLegendRow);
  return l;
}

namespace {

// The shaded band mean +- half over the epochs, clipped to the frame.
void band(cairo_t* cr, const PixelFrame& f, const std::vector<double>& mean, const std::vector<double>& half,
          Rgb colour) {
  if (half.empty() || mean.size() < 2) return;
  cairo_save(cr);
  plot::clip_to(cr, f);
  for (std::size_t e = 0; e < mean.size(); ++e) {
    const Vec2 p = f.to_pixel({static_cast<double>(e), mean[e] + half[e]});
    e == 0 ? cairo_move_to(cr, p.x, p.y) : cairo_line_to(cr, p.x, p.y);
  }
  for (std::size_t e = mean.size(); e-- > 0;) {
    const Vec2 p = f.to_pixel({static_cast<double>(e), mean[e] - half[e]});
    cairo_line_to(cr, p.x, p.y);
  }
  cairo_close_path(cr);
  plot::set_colour(cr, colour, 0.22);
  cairo_fill(cr);
  cairo_restore(cr);
}

std::vector<Vec2> curve(const std::vector<double>& ys) {
  std::vector<Vec2> pts;
  for (std::size_t e = 0; e < ys.size(); ++e) pts.push_back({static_cast<double>(e), ys[e]});
  return pts;
}

}  // namespace

std::vector<std::string> write_learning_curves(const std::vector<CurveSeries>& series, const std::string& title,
                                               const std::string& base) {
  const CurvesFigureLayout l = curves_figure_layout(series);
  const bool lone = series.size() == 1 && series[0].steps_band.empty();
  const plot::Draw draw = [&](cairo_t* cr) {
    plot::text(cr, title, l.width / 2.0, 34, 20, plot::Align::centre, plot::Align::end, 0.0, true);
    for (std::size_t k = 0; k < series.size(); ++k) {
      const CurveSeries& s = series[k];
      const Rgb c = palette::series[k % std::size(palette::series)];
      band(cr, l.steps, s.steps, s.steps_band, c);
      band(cr, l.success, s.success, s.success_band, c);
      if (!s.steps_raw.empty()) plot::polyline(cr, l.steps, curve(s.steps_raw), {0.7, 0.78, 0.88}, 1.0);
      plot::polyline(cr, l.steps, curve(s.steps), c, 2.5);
      plot::polyline(cr, l.success, curve(s.success), c, 2.5);
    }
    const std::string last = "the last " + std::to_string(kWindow) + " epochs";
    const std::string window = lone ? " (mean of " + last + ")" : "";
    plot::draw_axes(cr, l.steps, {lone ? "learning steps per epoch (faint), mean of " + last : "learning steps per epoch",
                                  "epoch", "learning steps"});
    plot::draw_axes(cr, l.success, {"success" + window, "epoch", "share of epochs reaching the target"});
    if (labelled(series)) {
      for (std::size_t k = 0; k < series.size(); ++k) {
        const double y = l.steps.top + l.steps.height + 72 + k * kLegendRow;
        plot::set_colour(cr, palette::series[k % std::size(palette::series)]);
        cairo_rectangle(cr, l.steps.left, y - 6, 28, 6);
        cairo_fill(cr);
        plot::text(cr, series[k].label, l.steps.left + 38, y, 15, plot::Align::start, plot::Align::end);
      }
    }
  };
  write_file_atomic(base + ".png", plot::render_png(l.width, l.height, draw));
  write_file_atomic(base + ".svg", plot::render_svg(l.width, l.height, draw));
  return {base + ".png", base + ".svg"};
}

std::vector<std::string> write_sweep_figures(const std::string& sweep_dir, const std::string& out_dir) {
  namespace fs = std::filesystem;
  const std::string dir = out_dir.empty() ? sweep_dir : out_dir;
  const auto series = sweep_curve_series((fs::path(sweep_dir) / "summary.csv").string());
  fs::create_directories(dir);
  const std::string spec_path = (fs::path(sweep_dir) / "sweep.json").string();
  const SweepSpec spec = parse_sweep_spec(read_file(spec_path), spec_path);
  const std::string map = fs::path(spec.map).stem().string();
  std::string presets = "preset " + spec.preset;
  for (const SweepAxis& a : spec.grid) {  // a preset axis: the combinations' own presets
    if (a.key != "preset") continue;
    presets = "presets";
    for (std::size_t k = 0; k < a.values.size(); ++k) presets += (k ? ", " : " ") + a.values[k];
  }
  return write_learning_curves(series,
                               "sweep on " + map + ", " + presets + ", seeds " +
                                   std::to_string(spec.first_seed) + "-" + std::to_string(spec.last_seed) +
                                   ": learning curves (mean across seeds, 95% band)",
                               (fs::path(dir) / "learning_curves").string());
}

}  // namespace rbfnav
