// Drawing primitives of the figures, on cairo (private to the engine): one
// drawing function renders to PNG and to SVG alike. Text is DejaVu Sans
// (fonts-dejavu-core), sized in pixels.
#pragma once

#include <cairo.h>

#include <functional>
#include <string>
#include <vector>

#include "rbfnav/figures/figure_layout.hpp"
#include "rbfnav/world/world.hpp"

namespace rbfnav::plot {

using Draw = std::function<void(cairo_t*)>;

/// The PNG file's bytes of a width x height pixel drawing (white first).
std::string render_png(int width, int height, const Draw& draw);
/// The same drawing as SVG text (1 pixel = 1 SVG user unit).
std::string render_svg(int width, int height, const Draw& draw);

void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0);

enum class Align { start, centre, end };

/// Text of `size` pixels in ink at (x, y), aligned horizontally and
/// vertically around that point; `angle` in radians, counter-clockwise.
/// Returns its advance (pixels).
double text(cairo_t* cr, const std::string& s, double x, double y, double size, Align h = Align::start,
            Align v = Align::end, double angle = 0.0, bool bold = false);

/// About `count` round tick values (1, 2, 5 x 10^k steps) within [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int count);
/// A tick label: the shortest of %g forms that tells the ticks apart.
std::string tick_label(double v, double step);

struct AxesText {
  std::string title, x_label, y_label;
  int x_ticks = 6, y_ticks = 6;
};
/// The frame's border, ticks with labels outside it, axis labels, title above.
void draw_axes(cairo_t* cr, const PixelFrame& f, const AxesText& t);

/// Clips drawing to the frame's plot area (cairo_save before, cairo_restore after).
void clip_to(cairo_t* cr, const PixelFrame& f);

/// Fills the world's obstacles inside the frame: grid cells exactly (one
/// image pixel per cell, nearest filter), vector shapes as paths, any
/// other world by sampling blocked() per output pixel.
void draw_obstacles(cairo_t* cr, const World& world, const PixelFrame& f, Rgb colour);

/// A polyline through world points (round joins).
void polyline(cairo_t* cr, const PixelFrame& f, const std::vector<Vec2>& points, Rgb colour, double width);
/// A disc of `radius` pixels at a world point, with an ink outline.
void marker(cairo_t* cr, const PixelFrame& f, Vec2 p, double radius, Rgb fill);

}  // namespace rbfnav::plot
