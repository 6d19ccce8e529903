#include "rbfnav/figures/run_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numbers>

#include "figures/plot_canvas.hpp"
#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/figures/learning_curves_figure.hpp"

namespace rbfnav {

namespace {
constexpr double kMapSide = 520;    // pixels of a trajectory panel's longer side
constexpr double kValueSide = 600;  // of a value panel's
constexpr double kLeft = 90, kRight = 30, kTop = 90, kBottom = 80;
constexpr int kColumns = 3;

std::string run_title(const RunOutputs& run) {
  return run.map.name + ", preset " + run.config.options.preset + ", seed " + std::to_string(run.config.options.seed);
}

plot::AxesText map_axes(std::string title) { return {std::move(title), "x", "y"}; }

// The target: its disc of target_radius (world units) and a marker.
void draw_target(cairo_t* cr, const PixelFrame& f, const RunOutputs& run) {
  const Vec2 c = f.to_pixel(run.map.target);
  const double r = run.config.options.robot.target_radius * f.width / f.data.width();
  cairo_save(cr);
  plot::clip_to(cr, f);
  cairo_new_sub_path(cr);
  cairo_arc(cr, c.x, c.y, std::max(r, 1.0), 0.0, 2 * std::numbers::pi);
  plot::set_colour(cr, palette::target, 0.25);
  cairo_fill_preserve(cr);
  plot::set_colour(cr, palette::target);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  cairo_restore(cr);
  plot::marker(cr, f, run.map.target, 5.0, palette::target);
}

}  // namespace

TrajectoryFigureLayout trajectory_figure_layout(const RunOutputs& run) {
  TrajectoryFigureLayout l;
  const Box b = run.map.world->bounds();
  const PixelFrame proto = map_frame(b, 0, 0, kMapSide);
  const double cell_w = kLeft + proto.width + kRight, cell_h = kTop + proto.height + kBottom - 30;
  const int n = static_cast<int>(run.paths.size());
  const int cols = std::clamp(n, 1, kColumns);
  const int rows = std::max(1, (n + cols - 1) / cols);
  for (int k = 0; k < n; ++k)
    l.panels.push_back(map_frame(b, (k % cols) * cell_w + kLeft, 30 + (k / cols) * cell_h + kTop, kMapSide));
  l.width = static_cast<int>(std::ceil(cols * cell_w));
  l.height = static_cast<int>(std::ceil(30 + rows * cell_h + 30));
  return l;
}

ValueFigureLayout value_figure_layout(const RunOutputs& run) {
  ValueFigureLayout l;
  const Box b = run.map.world->bounds();
  l.before = map_frame(b, kLeft, kTop, kValueSide);
  l.after = map_frame(b, kLeft + l.before.width + kLeft + 20, kTop, kValueSide);
  l.lo = std::numeric_limits<double>::infinity();
  l.hi = -l.lo;
  for (const ValueGrid* g : {&run.value_before, &run.value_after})
    for (double v : g->v) {
      l.lo = std::min(l.lo, v);
      l.hi = std::max(l.hi, v);
    }
  if (!(l.hi > l.lo)) l.hi = l.lo + 1.0;
  l.colour_bar = {l.after.left + l.after.width + 40, l.after.top, 24, l.after.height, {{0.0, l.lo}, {1.0, l.hi}}};
  l.width = static_cast<int>(std::ceil(l.colour_bar.left + l.colour_bar.width + 130));
  l.height = static_cast<int>(std::ceil(kTop + l.before.height + kBottom));
  return l;
}

Rgb value_colour(const ValueFigureLayout& l, double v) { return viridis((v - l.lo) / (l.hi - l.lo)); }

namespace {

void draw_trajectories(cairo_t* cr, const RunOutputs& run, const TrajectoryFigureLayout& l) {
  plot::text(cr, run_title(run) + ": the path of each recorded epoch", l.width / 2.0, 34, 20, plot::Align::centre,
             plot::Align::end, 0.0, true);
  for (std::size_t k = 0; k < l.panels.size(); ++k) {
    const PixelFrame& f = l.panels[k];
    const RecordedPath& path = run.paths[k];
    plot::draw_obstacles(cr, *run.map.world, f, palette::obstacle);
    draw_target(cr, f, run);
    plot::polyline(cr, f, path.points, palette::trajectory, 2.5);
    if (!path.points.empty()) plot::marker(cr, f, path.points.front(), 5.0, palette::start);
    std::string title = "epoch " + std::to_string(path.epoch);
    if (path.epoch >= 0 && static_cast<std::size_t>(path.epoch) < run.metrics.size()) {
      const EpochMetrics& m = run.metrics[static_cast<std::size_t>(path.epoch)];
      title += m.reached ? ": reached in " + std::to_string(m.learning_steps) + " steps" : ": did not reach";
    }
    plot::draw_axes(cr, f, map_axes(title));
  }
  // A legend under the first row's title line.
  const double y = 62;
  double x = l.panels.empty() ? kLeft : l.panels[0].left;
  auto key = [&](Rgb c, const std::string& s, bool line) {
    if (line) {
      plot::set_colour(cr, c);
      cairo_rectangle(cr, x, y - 7, 26, 3);
      cairo_fill(cr);
      x += 34;
    } else {
      cairo_save(cr);
      plot::set_colour(cr, c);
      cairo_new_sub_path(cr);
      cairo_arc(cr, x + 6, y - 5, 5, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
      cairo_restore(cr);
      x += 18;
    }
    x += plot::text(cr, s, x, y, 15) + 24;
  };
  key(palette::trajectory, "path", true);
  key(palette::start, "start", false);
  key(palette::target, "target (disc: target radius)", false);
  key(palette::obstacle, "obstacle", false);
}

void draw_heat(cairo_t* cr, const PixelFrame& f, const ValueGrid& g, const ValueFigureLayout& l) {
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.nx, g.ny);
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int r = 0; r < g.ny; ++r)
    for (int i = 0; i < g.nx; ++i) {
      const Rgb c = value_colour(l, g.at(i, g.ny - 1 - r));
      auto* px = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(r) * stride) + i;
      *px = (static_cast<std::uint32_t>(std::lround(c.r * 255)) << 16) |
            (static_cast<std::uint32_t>(std::lround(c.g * 255)) << 8) |
            static_cast<std::uint32_t>(std::lround(c.b * 255));
    }
  cairo_surface_mark_dirty(img);
  cairo_save(cr);
  plot::clip_to(cr, f);
  // Image pixel (i, r) is centred on node (i, ny - 1 - r).
  const Vec2 top_left = f.to_pixel({g.origin.x - g.dx / 2, g.origin.y + (g.ny - 0.5) * g.dy});
  cairo_translate(cr, top_left.x, top_left.y);
  cairo_scale(cr, g.dx * f.width / f.data.width(), g.dy * f.height / f.data.height());
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(img);
}

void draw_colour_bar(cairo_t* cr, const ValueFigureLayout& l) {
  const PixelFrame& f = l.colour_bar;
  constexpr int steps = 256;
  for (int k = 0; k < steps; ++k) {
    plot::set_colour(cr, viridis((k + 0.5) / steps));
    const double y0 = f.top + f.height * (1.0 - (k + 1.0) / steps);
    cairo_rectangle(cr, f.left, y0, f.width, f.height / steps + 0.5);
    cairo_fill(cr);
  }
  plot::set_colour(cr, palette::ink);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, f.left + 0.5, f.top + 0.5, f.width - 1, f.height - 1);
  cairo_stroke(cr);
  const auto ticks = plot::nice_ticks(l.lo, l.hi, 8);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  for (double v : ticks) {
    const double y = std::round(f.to_pixel({0.0, v}).y) + 0.5;
    cairo_move_to(cr, f.left + f.width, y);
    cairo_line_to(cr, f.left + f.width + 6, y);
    cairo_stroke(cr);
    plot::text(cr, plot::tick_label(v, step), f.left + f.width + 10, y, 14, plot::Align::start, plot::Align::centre);
  }
  plot::text(cr, "V(x)", f.left + f.width / 2, f.top - 12, 16, plot::Align::centre);
}

void draw_values(cairo_t* cr, const RunOutputs& run, const ValueFigureLayout& l, bool path) {
  plot::text(cr, run_title(run) + ": the value function V(x)", l.width / 2.0, 34, 20, plot::Align::centre,
             plot::Align::end, 0.0, true);
  const int last = run.metrics.empty() ? 0 : run.metrics.back().epoch + 1;
  const std::pair<const PixelFrame*, const ValueGrid*> panels[] = {{&l.before, &run.value_before},
                                                                   {&l.after, &run.value_after}};
  for (const auto& [f, g] : panels) {
    draw_heat(cr, *f, *g, l);
    plot::draw_obstacles(cr, *run.map.world, *f, palette::obstacle_on_value);
    draw_target(cr, *f, run);
  }
  const bool with_path = path && !run.paths.empty();
  if (with_path) {
    plot::polyline(cr, l.after, run.paths.back().points, palette::trajectory_on_value, 2.0);
    if (!run.paths.back().points.empty())
      plot::marker(cr, l.after, run.paths.back().points.front(), 5.0, palette::start);
  }
  plot::draw_axes(cr, l.before, map_axes("before learning"));
  const std::string after = "after " + std::to_string(last) + " epochs" +
                            (with_path ? ", the path of epoch " + std::to_string(run.paths.back().epoch) : "");
  plot::draw_axes(cr, l.after, map_axes(after));
  draw_colour_bar(cr, l);
}

}  // namespace

std::vector<std::string> run_figure_names() {
  std::vector<std::string> names;
  for (const char* base : {"trajectories", "value", "learning_curves"})
    for (const char* ext : {".png", ".svg"}) names.push_back(std::string(base) + ext);
  return names;
}

std::vector<std::string> missing_run_figures(const std::string& dir) {
  std::vector<std::string> missing;
  for (std::string& n : run_figure_names())
    if (!std::filesystem::exists(std::filesystem::path(dir) / n)) missing.push_back(std::move(n));
  return missing;
}

std::vector<std::string> write_run_figures(const RunOutputs& run, const std::string& out_dir,
                                           const RunFigureOptions& options) {
  namespace fs = std::filesystem;
  fs::create_directories(out_dir);
  std::vector<std::string> written;
  auto both = [&](const std::string& name, int w, int h, const plot::Draw& draw) {
    const std::string base = (fs::path(out_dir) / name).string();
    write_file_atomic(base + ".png", plot::render_png(w, h, draw));
    write_file_atomic(base + ".svg", plot::render_svg(w, h, draw));
    written.push_back(base + ".png");
    written.push_back(base + ".svg");
  };
  const TrajectoryFigureLayout tl = trajectory_figure_layout(run);
  both("trajectories", tl.width, tl.height, [&](cairo_t* cr) { draw_trajectories(cr, run, tl); });
  const ValueFigureLayout vl = value_figure_layout(run);
  both("value", vl.width, vl.height, [&](cairo_t* cr) { draw_values(cr, run, vl, options.path_on_value); });
  for (const std::string& f : write_learning_curves({run_curve_series(run.metrics)},
                                                    run_title(run) + ": learning curves",
                                                    (fs::path(out_dir) / "learning_curves").string()))
    written.push_back(f);
  return written;
}

}  // namespace rbfnav
