// The figures, checked on their pixels: the PNGs are read back and the
// obstacles, the paths, the heat map's colours and the learning curves are
// looked for where the map and the run's files say they are.
#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "rbfnav/base/error.hpp"
#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/figures/learning_curves_figure.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/figures/run_figures.hpp"
#include "rbfnav/experiment/sweep.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rbfnav;

// A PNG read back: colours per pixel, channels in [0, 1].
class Image {
 public:
  explicit Image(const fs::path& path) {
    cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
    EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << path;
    width_ = cairo_image_surface_get_width(s);
    height_ = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* d = cairo_image_surface_get_data(s);
    px_.resize(static_cast<std::size_t>(width_) * height_);
    for (int r = 0; r < height_; ++r)
      for (int c = 0; c < width_; ++c)
        px_[static_cast<std::size_t>(r) * width_ + c] =
            *reinterpret_cast<const std::uint32_t*>(d + static_cast<std::size_t>(r) * stride + 4 * c);
    cairo_surface_destroy(s);
  }
  int width() const { return width_; }
  int height() const { return height_; }
  // The pixel containing the point (x, y) in pixel coordinates.
  Rgb at(double x, double y) const {
    const int c = static_cast<int>(std::floor(x)), r = static_cast<int>(std::floor(y));
    const std::uint32_t v = px_.at(static_cast<std::size_t>(r) * width_ + c);
    return {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0};
  }

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint32_t> px_;
};

double colour_distance(Rgb a, Rgb b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a, ap = p - a;
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  const double t = len2 > 0 ? std::clamp((ap.x * ab.x + ap.y * ab.y) / len2, 0.0, 1.0) : 0.0;
  const Vec2 q = a + t * ab;
  return std::hypot(p.x - q.x, p.y - q.y);
}

// Pixel distance from pixel point q to the nearest drawn path of the panel.
double distance_to_path(const PixelFrame& f, const std::vector<Vec2>& path, Vec2 q) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    d = std::min(d, segment_distance(q, f.to_pixel(path[k]), f.to_pixel(path[k + 1])));
  if (!path.empty()) d = std::min(d, std::hypot(q.x - f.to_pixel(path[0]).x, q.y - f.to_pixel(path[0]).y));
  return d;
}

// Pixel points every 3 pixels along a drawn path, leaving out those within 8
// pixels of its start marker and within target_clear of the target's.
std::vector<Vec2> path_pixels(const PixelFrame& f, const std::vector<Vec2>& path, Vec2 target, double target_clear) {
  std::vector<Vec2> out;
  if (path.empty()) return out;
  const Vec2 s = f.to_pixel(path[0]), t = f.to_pixel(target);
  for (std::size_t p = 0; p + 1 < path.size(); ++p) {
    const Vec2 a = f.to_pixel(path[p]), b = f.to_pixel(path[p + 1]);
    const int n = static_cast<int>(std::hypot(b.x - a.x, b.y - a.y) / 3);
    for (int i = 0; i < n; ++i) {
      const Vec2 q = a + (static_cast<double>(i) / n) * (b - a);
      if (std::hypot(q.x - s.x, q.y - s.y) < 8 || std::hypot(q.x - t.x, q.y - t.y) < target_clear) continue;
      out.push_back(q);
    }
  }
  return out;
}

class Figures : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rbfnav_figures_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Trains `epochs` epochs on the map into dir_/run and draws its figures.
  RunOutputs train_and_draw(const std::string& map_name, int epochs) {
    ExperimentOptions o = preset_options("default");
    o.epochs = epochs;
    o.seed = 3;
    validate(o);
    const MapSpec map = load_map(map_name, o.map);
    run_training(map, o, (dir_ / "run").string());
    RunOutputs run = load_run_outputs((dir_ / "run").string());
    const auto written = write_run_figures(run, (dir_ / "run").string());
    EXPECT_EQ(written.size(), 6u);
    for (const std::string& w : written) EXPECT_GT(fs::file_size(w), 1000u) << w;
    return run;
  }

  // Checks the trajectory panels: obstacles where the world is blocked,
  // white where it is free, the path's colour along each path.
  void check_trajectory_panels(const RunOutputs& run) {
    const TrajectoryFigureLayout l = trajectory_figure_layout(run);
    const Image img(dir_ / "run" / "trajectories.png");
    ASSERT_EQ(img.width(), l.width);
    ASSERT_EQ(img.height(), l.height);
    EXPECT_LE(img.width(), 1920);
    ASSERT_EQ(l.panels.size(), run.paths.size());
    const World& world = *run.map.world;
    const double target_px = run.config.options.robot.target_radius * l.panels[0].width / l.panels[0].data.width();
    int checked_path = 0, on_path = 0;
    for (std::size_t k = 0; k < l.panels.size(); ++k) {
      const PixelFrame& f = l.panels[k];
      const auto& path = run.paths[k].points;
      int obstacle = 0, free = 0;
      for (double py = f.top + 4.5; py < f.top + f.height - 4; py += 3)
        for (double px = f.left + 4.5; px < f.left + f.width - 4; px += 3) {
          const Vec2 q{px, py};
          const Vec2 tq = f.to_pixel(run.map.target);
          if (std::hypot(q.x - tq.x, q.y - tq.y) < std::max(target_px, 6.0) + 3) continue;
          if (distance_to_path(f, path, q) < 8) continue;
          // The world under the pixel and its 8 neighbours, all of one kind.
          int blocked = 0;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const double wx = f.data.lo.x + (px + dx - f.left) / f.width * f.data.width();
              const double wy = f.data.hi.y - (py + dy - f.top) / f.height * f.data.height();
              blocked += world.blocked({wx, wy}) ? 1 : 0;
            }
          if (blocked == 9) {
            ++obstacle;
            ASSERT_LT(colour_distance(img.at(px, py), palette::obstacle), 0.01) << "panel " << k << " at " << px << "," << py;
          } else if (blocked == 0) {
            ++free;
            ASSERT_LT(colour_distance(img.at(px, py), palette::background), 0.01) << "panel " << k << " at " << px << "," << py;
          }
        }
      EXPECT_GT(obstacle, 200) << "panel " << k;
      EXPECT_GT(free, 1000) << "panel " << k;
      // The path, away from the markers.
      for (const Vec2 q : path_pixels(f, path, run.map.target, std::max(target_px, 6.0) + 3)) {
        ++checked_path;
        on_path += colour_distance(img.at(q.x, q.y), palette::trajectory) < 0.25 ? 1 : 0;
      }
    }
    EXPECT_GT(checked_path, 30);
    EXPECT_GE(on_path, 0.95 * checked_path);
  }
  fs::path dir_;
};

TEST_F(Figures, Env1TrajectoriesValueSurfaceAndCurvesAreWhereTheRunSays) {
  const RunOutputs run = train_and_draw("env1", 25);
  EXPECT_EQ(run.paths.size(), 4u);  // epochs 0, 10, 20, 24
  check_trajectory_panels(run);

  // The heat maps: each free pixel away from the drawing over it has the
  // colour of its nearest value-grid node.
  const ValueFigureLayout l = value_figure_layout(run);
  const Image img(dir_ / "run" / "value.png");
  ASSERT_EQ(img.width(), l.width);
  ASSERT_EQ(img.height(), l.height);
  EXPECT_LE(img.width(), 1920);
  const std::pair<const PixelFrame*, const ValueGrid*> panels[] = {{&l.before, &run.value_before},
                                                                   {&l.after, &run.value_after}};
  for (const auto& [f, g] : panels) {
    int checked = 0;
    for (double py = f->top + 5.5; py < f->top + f->height - 5; py += 7)
      for (double px = f->left + 5.5; px < f->left + f->width - 5; px += 7) {
        const Vec2 w{f->data.lo.x + (px - f->left) / f->width * f->data.width(),
                     f->data.hi.y - (py - f->top) / f->height * f->data.height()};
        const double u = (w.x - g->origin.x) / g->dx, v = (w.y - g->origin.y) / g->dy;
        if (std::abs(u - std::round(u)) > 0.3 || std::abs(v - std::round(v)) > 0.3) continue;  // near a cell edge
        if (run.map.world->clearance(w) < 0.5) continue;
        if (std::hypot(w.x - run.map.target.x, w.y - run.map.target.y) < 1.5) continue;
        if (f == &l.after && distance_to_path(*f, run.paths.back().points, {px, py}) < 8) continue;
        const double value = g->at(static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v)));
        ASSERT_LT(colour_distance(img.at(px, py), value_colour(l, value)), 2.5 / 255) << px << "," << py;
        ++checked;
      }
    EXPECT_GT(checked, 1000);
  }
  // The last path is drawn in white over "after"; with path_on_value off,
  // those pixels are the heat map's.
  {
    const RunFigureOptions no_path{false};
    write_run_figures(run, (dir_ / "no_path").string(), no_path);
    const Image bare(dir_ / "no_path" / "value.png");
    int checked = 0, white = 0, white_without = 0;
    for (const Vec2 q : path_pixels(l.after, run.paths.back().points, run.map.target, 12)) {
      ++checked;
      white += colour_distance(img.at(q.x, q.y), palette::trajectory_on_value) < 0.25 ? 1 : 0;
      white_without += colour_distance(bare.at(q.x, q.y), palette::trajectory_on_value) < 0.25 ? 1 : 0;
    }
    EXPECT_GT(checked, 20);
    EXPECT_GE(white, 0.95 * checked);
    EXPECT_EQ(white_without, 0);
  }
  // The colour bar runs from viridis(0) at the bottom to viridis(1) at the top.
  const PixelFrame& bar = l.colour_bar;
  EXPECT_LT(colour_distance(img.at(bar.left + bar.width / 2, bar.top + bar.height - 3), viridis(0.0)), 0.03);
  EXPECT_LT(colour_distance(img.at(bar.left + bar.width / 2, bar.top + 3), viridis(1.0)), 0.03);

  // The learning curve: the 10-epoch mean of steps passes through its points.
  const CurveSeries s = run_curve_series(run.metrics);
  const CurvesFigureLayout c = curves_figure_layout({s});
  const Image curves(dir_ / "run" / "learning_curves.png");
  ASSERT_EQ(curves.width(), c.width);
  ASSERT_EQ(curves.height(), c.height);
  int on_line = 0;
  for (std::size_t e = 1; e + 1 < s.steps.size(); ++e) {
    const Vec2 q = c.steps.to_pixel({static_cast<double>(e), s.steps[e]});
    on_line += colour_distance(curves.at(q.x, q.y), palette::series[0]) < 0.25 ? 1 : 0;
  }
  EXPECT_GE(on_line, static_cast<int>(s.steps.size()) - 4);

  // The SVG twins are complete documents of the same size.
  std::ifstream in(dir_ / "run" / "value.svg");
  std::stringstream svg;
  svg << in.rdbuf();
  EXPECT_EQ(svg.str().rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.str().find("width=\"" + std::to_string(l.width) + "pt\""), std::string::npos);
  EXPECT_NE(svg.str().find("</svg>"), std::string::npos);
}

TEST_F(Figures, GridMapCellsAreDrawnExactly) {
  // A 40 x 30 MovingAI map: a wall with a gap, and a block.
  std::ostringstream m;
  m << "type octile\nheight 30\nwidth 40\nmap\n";
  for (int r = 0; r < 30; ++r) {
    for (int c = 0; c < 40; ++c) {
      const bool wall = c == 20 && (r < 12 || r > 17);
      const bool block = c >= 5 && c < 10 && r >= 20 && r < 26;
      m << (wall || block ? '@' : '.');
    }
    m << '\n';
  }
  std::ofstream(dir_ / "gap.map") << m.str();
  const RunOutputs run = train_and_draw((dir_ / "gap.map").string(), 12);
  check_trajectory_panels(run);
}

TEST_F(Figures, SweepCurvesShowTheMeanAndTheBandAcrossSeeds) {
  SweepSpec spec;
  spec.map = "env1";
  spec.preset = "paper";  // its runs differ across seeds: bands wide enough to sample
  spec.epochs = 12;
  spec.first_seed = 1;
  spec.last_seed = 4;
  spec.grid = {{"learner.eta", {"0.3", "0.6"}}};
  const SweepPlan plan = plan_sweep(spec);
  ASSERT_TRUE(run_sweep(plan, (dir_ / "sweep").string(), 2));
  write_sweep_summary(plan, (dir_ / "sweep").string());
  write_sweep_figures((dir_ / "sweep").string(), (dir_ / "fig").string());
  const auto series = sweep_curve_series((dir_ / "sweep" / "summary.csv").string());
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0].label, "learner.eta=0.3");
  EXPECT_EQ(series[1].label, "learner.eta=0.6");
  const CurvesFigureLayout l = curves_figure_layout(series);
  const Image img(dir_ / "fig" / "learning_curves.png");
  ASSERT_EQ(img.width(), l.width);
  ASSERT_EQ(img.height(), l.height);
  // Where only one combination's band covers a pixel (and no line runs), the
  // pixel is that band's tint: 22% of the series colour over white.
  int tinted = 0;
  for (std::size_t e = 1; e + 1 < series[0].steps.size(); ++e) {
    const double x = l.steps.to_pixel({static_cast<double>(e), 0.0}).x;
    for (std::size_t k = 0; k < 2; ++k) {
      const CurveSeries& s = series[k];
      const CurveSeries& o = series[1 - k];
      const double y_value = s.steps[e] + 0.6 * s.steps_band[e];
      const double y = l.steps.to_pixel({0.0, y_value}).y;
      const double mean_px = l.steps.to_pixel({0.0, s.steps[e]}).y;
      const double top_px = l.steps.to_pixel({0.0, s.steps[e] + s.steps_band[e]}).y;
      if (mean_px - y < 6 || y - top_px < 6) continue;  // a band too thin to hold a clean pixel
      const double olo = l.steps.to_pixel({0.0, o.steps[e] - o.steps_band[e]}).y;
      const double ohi = l.steps.to_pixel({0.0, o.steps[e] + o.steps_band[e]}).y;
      if (y <= olo + 6 && y >= ohi - 6) continue;  // the other band is there too
      // Lines from neighbouring epochs can cross the column: look for the tint near it.
      const Rgb c = palette::series[k];
      const Rgb tint{0.22 * c.r + 0.78, 0.22 * c.g + 0.78, 0.22 * c.b + 0.78};
      tinted += colour_distance(img.at(x, y), tint) < 0.02 ? 1 : 0;
    }
  }
  EXPECT_GT(tinted, 3);
}

TEST_F(Figures, AFolderThatIsNotAFinishedRunIsNamed) {
  try {
    load_run_outputs(dir_.string());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a finished rbfnav run: no config.yaml"), std::string::npos) << e.what();
  }
  std::ofstream(dir_ / "metrics.csv")
      << "epoch,learning_steps,simulation_steps,path_length,reflexes,escapes,reached,start_x,start_y,straight_line\n"
      << "0,10,100,5.5,0,0,1,1,2,3\n1,10,x,5.5,0,0,1,1,2,3\n";
  try {
    read_metrics_csv((dir_ / "metrics.csv").string());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("field 3 is not a finite number"), std::string::npos) << e.what();
  }
}

}  // namespace
