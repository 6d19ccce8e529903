#include "figures/plot_canvas.hpp"

#include <cairo-svg.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <type_traits>

#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/world/vector_world.hpp"

namespace rbfnav {

Rgb viridis(double t) {
  static constexpr Rgb stops[] = {{0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530},
                                  {0.207, 0.372, 0.553}, {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551},
                                  {0.135, 0.659, 0.518}, {0.267, 0.749, 0.441}, {0.478, 0.821, 0.318},
                                  {0.741, 0.873, 0.150}, {0.993, 0.906, 0.144}};
  if (!(t > 0.0)) return stops[0];
  if (t >= 1.0) return stops[10];
  const double u = t * 10.0;
  const int k = std::min(static_cast<int>(u), 9);
  const double w = u - k;
  const Rgb a = stops[k], b = stops[k + 1];
  return {a.r + w * (b.r - a.r), a.g + w * (b.g - a.g), a.b + w * (b.b - a.b)};
}

namespace plot {

namespace {

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t s, const char* what) {
  if (s != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string(what) + ": " + cairo_status_to_string(s));
}

void draw_on(cairo_surface_t* surface, int width, int height, const Draw& draw) {
  cairo_t* cr = cairo_create(surface);
  set_colour(cr, palette::background);
  cairo_rectangle(cr, 0, 0, width, height);
  cairo_fill(cr);
  draw(cr);
  const cairo_status_t s = cairo_status(cr);
  cairo_destroy(cr);
  check(s, "drawing a figure");
}

}  // namespace

std::string render_png(int width, int height, const Draw& draw) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  std::string bytes;
  try {
    draw_on(surface, width, height, draw);
    check(cairo_surface_write_to_png_stream(surface, append_bytes, &bytes), "writing a PNG");
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
  return bytes;
}

std::string render_svg(int width, int height, const Draw& draw) {
  std::string bytes;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append_bytes, &bytes, width, height);
  try {
    draw_on(surface, width, height, draw);
    cairo_surface_finish(surface);
    check(cairo_surface_status(surface), "writing an SVG");
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_destroy(surface);
  return bytes;
}

void set_colour(cairo_t* cr, Rgb c, double alpha) {
  if (alpha >= 1.0)
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
  else
    cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

double text(cairo_t* cr, const std::string& s, double x, double y, double size, Align h, Align v, double angle,
            bool bold) {
  cairo_save(cr);
  set_colour(cr, palette::ink);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -angle);
  const double dx = h == Align::start ? 0.0 : h == Align::centre ? -e.x_advance / 2 : -e.x_advance;
  // Vertical placement by the font size, not the glyphs, so labels line up.
  const double dy = v == Align::end ? 0.0 : v == Align::centre ? 0.36 * size : 0.72 * size;
  cairo_move_to(cr, dx, dy);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
  return e.x_advance;
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
  std::vector<double> ticks;
  if (!(hi > lo) || count < 1) {
    ticks.push_back(lo);
    return ticks;
  }
  const double raw = (hi - lo) / count;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  const double eps = 1e-9 * step;
  for (double t = std::ceil((lo - eps) / step) * step; t <= hi + eps; t += step)
    ticks.push_back(std::abs(t) < eps ? 0.0 : t);
  return ticks;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 6), v);
  return buf;
}

void draw_axes(cairo_t* cr, const PixelFrame& f, const AxesText& t) {
  constexpr double tick_size = 14.0, label_size = 16.0, title_size = 18.0, tick_length = 6.0;
  cairo_save(cr);
  set_colour(cr, palette::ink);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, f.left + 0.5, f.top + 0.5, f.width - 1.0, f.height - 1.0);
  cairo_stroke(cr);
  const auto xs = nice_ticks(f.data.lo.x, f.data.hi.x, t.x_ticks);
  const double xstep = xs.size() > 1 ? xs[1] - xs[0] : 1.0;
  for (double x : xs) {
    const double px = std::round(f.to_pixel({x, f.data.lo.y}).x) + 0.5;
    cairo_move_to(cr, px, f.top + f.height);
    cairo_line_to(cr, px, f.top + f.height + tick_length);
    cairo_stroke(cr);
    text(cr, tick_label(x, xstep), px, f.top + f.height + tick_length + 3, tick_size, Align::centre, Align::start);
  }
  const auto ys = nice_ticks(f.data.lo.y, f.data.hi.y, t.y_ticks);
  const double ystep = ys.size() > 1 ? ys[1] - ys[0] : 1.0;
  for (double y : ys) {
    const double py = std::round(f.to_pixel({f.data.lo.x, y}).y) + 0.5;
    cairo_move_to(cr, f.left, py);
    cairo_line_to(cr, f.left - tick_length, py);
    cairo_stroke(cr);
    text(cr, tick_label(y, ystep), f.left - tick_length - 4, py, tick_size, Align::end, Align::centre);
  }
  if (!t.x_label.empty())
    text(cr, t.x_label, f.left + f.width / 2, f.top + f.height + tick_length + 24, label_size, Align::centre,
         Align::start);
  if (!t.y_label.empty())
    text(cr, t.y_label, f.left - 52, f.top + f.height / 2, label_size, Align::centre, Align::end,
         std::numbers::pi / 2);
  if (!t.title.empty())
    text(cr, t.title, f.left + f.width / 2, f.top - 10, title_size, Align::centre, Align::end, 0.0, true);
  cairo_restore(cr);
}

void clip_to(cairo_t* cr, const PixelFrame& f) {
  cairo_rectangle(cr, f.left, f.top, f.width, f.height);
  cairo_clip(cr);
}

namespace {

// Puts cairo's user space in world units: x right, y up.
void world_transform(cairo_t* cr, const PixelFrame& f) {
  cairo_translate(cr, f.left, f.top + f.height);
  cairo_scale(cr, f.width / f.data.width(), -f.height / f.data.height());
  cairo_translate(cr, -f.data.lo.x, -f.data.lo.y);
}

// Paints `colour` through an A8 mask of w x h pixels, pixel (c, r) set
// where on(c, r); the caller's transform maps mask pixels to the page.
void paint_mask(cairo_t* cr, int w, int h, const std::function<bool(int, int)>& on, Rgb colour) {
  cairo_surface_t* mask = cairo_image_surface_create(CAIRO_FORMAT_A8, w, h);
  cairo_surface_flush(mask);
  unsigned char* data = cairo_image_surface_get_data(mask);
  const int stride = cairo_image_surface_get_stride(mask);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) data[static_cast<std::size_t>(r) * stride + c] = on(c, r) ? 255 : 0;
  cairo_surface_mark_dirty(mask);
  set_colour(cr, colour);
  cairo_pattern_t* p = cairo_pattern_create_for_surface(mask);
  cairo_pattern_set_filter(p, CAIRO_FILTER_NEAREST);
  cairo_mask(cr, p);
  cairo_pattern_destroy(p);
  cairo_surface_destroy(mask);
}

}  // namespace

void draw_obstacles(cairo_t* cr, const World& world, const PixelFrame& f, Rgb colour) {
  cairo_save(cr);
  clip_to(cr, f);
  if (const auto* grid = dynamic_cast<const GridWorld*>(&world)) {
    const int w = grid->width(), h = grid->height();
    world_transform(cr, f);
    // Mask pixel (c, r) is cell (c, h - 1 - r): flip the image's rows up.
    cairo_translate(cr, grid->origin().x, grid->origin().y + h * grid->cell_size());
    cairo_scale(cr, grid->cell_size(), -grid->cell_size());
    paint_mask(cr, w, h, [&](int c, int r) { return grid->cell_blocked(c, h - 1 - r); }, colour);
  } else if (const auto* vec = dynamic_cast<const VectorWorld*>(&world)) {
    world_transform(cr, f);
    set_colour(cr, colour);
    for (const Obstacle& o : vec->obstacles()) {
      std::visit(
          [&](const auto& s) {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, RectObstacle>) {
              cairo_rectangle(cr, s.box.lo.x, s.box.lo.y, s.box.width(), s.box.height());
            } else if constexpr (std::is_same_v<S, CircleObstacle>) {
              cairo_new_sub_path(cr);
              cairo_arc(cr, s.centre.x, s.centre.y, s.radius, 0.0, 2 * std::numbers::pi);
            } else {
              cairo_move_to(cr, s.vertices[0].x, s.vertices[0].y);
              for (std::size_t k = 1; k < s.vertices.size(); ++k) cairo_line_to(cr, s.vertices[k].x, s.vertices[k].y);
              cairo_close_path(cr);
            }
            cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
            cairo_fill(cr);
          },
          o);
    }
  } else {
    const int w = static_cast<int>(std::ceil(f.width)), h = static_cast<int>(std::ceil(f.height));
    cairo_translate(cr, f.left, f.top);
    paint_mask(cr, w, h, [&](int c, int r) {
      return world.blocked({f.data.lo.x + (c + 0.5) / f.width * f.data.width(),
                            f.data.hi.y - (r + 0.5) / f.height * f.data.height()});
    }, colour);
  }
  cairo_restore(cr);
}

void polyline(cairo_t* cr, const PixelFrame& f, const std::vector<Vec2>& points, Rgb colour, double width) {
  if (points.size() < 2) return;
  cairo_save(cr);
  clip_to(cr, f);
  set_colour(cr, colour);
  cairo_set_line_width(cr, width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec2 p = f.to_pixel(points[k]);
    if (k == 0)
      cairo_move_to(cr, p.x, p.y);
    else
      cairo_line_to(cr, p.x, p.y);
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

void marker(cairo_t* cr, const PixelFrame& f, Vec2 p, double radius, Rgb fill) {
  const Vec2 q = f.to_pixel(p);
  cairo_save(cr);
  cairo_new_sub_path(cr);
  cairo_arc(cr, q.x, q.y, radius, 0.0, 2 * std::numbers::pi);
  set_colour(cr, fill);
  cairo_fill_preserve(cr);
  set_colour(cr, palette::ink);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  cairo_restore(cr);
}

}  // namespace plot
}  // namespace rbfnav
