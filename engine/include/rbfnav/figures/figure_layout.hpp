// What the figures share: where data lands in pixels, the palette, and the
// colour map of the value heat maps. Public so that a test (or a user
// overlaying their own drawing) can find a world point's pixel and the
// colour it should have.
//
// Thread safety: plain values and pure functions.
#pragma once

#include <cmath>

#include "rbfnav/base/geometry.hpp"

namespace rbfnav {

/// An RGB colour, each channel in [0, 1].
struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
};

/// A plot area: the pixel rectangle [left, left + width] x [top, top +
/// height] showing the data box, y up (the data's lo.y at the bottom edge).
struct PixelFrame {
  double left = 0.0, top = 0.0, width = 0.0, height = 0.0;  ///< pixels
  Box data;
  Vec2 to_pixel(Vec2 p) const {
    return {left + (p.x - data.lo.x) / data.width() * width,
            top + (data.hi.y - p.y) / data.height() * height};
  }
  bool contains_pixel(double px, double py) const {
    return px >= left && px <= left + width && py >= top && py <= top + height;
  }
};

/// A frame of the given pixel size at (left, top) for a map's bounds, the
/// map's aspect kept: the longer side gets `side` pixels.
inline PixelFrame map_frame(Box bounds, double left, double top, double side) {
  const double s = side / std::max(bounds.width(), bounds.height());
  return {left, top, bounds.width() * s, bounds.height() * s, bounds};
}

/// The palette of the figures.
namespace palette {
inline constexpr Rgb background{1.0, 1.0, 1.0};
inline constexpr Rgb ink{0.0, 0.0, 0.0};                ///< frames, ticks, text
inline constexpr Rgb obstacle{0.25, 0.25, 0.25};        ///< on white map panels
inline constexpr Rgb obstacle_on_value{0.6, 0.6, 0.6};  ///< over the heat map
inline constexpr Rgb trajectory{0.84, 0.15, 0.16};      ///< the path on map panels
inline constexpr Rgb trajectory_on_value{1.0, 1.0, 1.0};
inline constexpr Rgb start{0.17, 0.63, 0.17};
inline constexpr Rgb target{0.12, 0.47, 0.71};
/// Line colours of learning curves, one per series (cycled).
inline constexpr Rgb series[] = {{0.12, 0.47, 0.71}, {0.84, 0.15, 0.16}, {0.17, 0.63, 0.17},
                                 {1.0, 0.5, 0.05},   {0.58, 0.4, 0.74},  {0.55, 0.34, 0.29},
                                 {0.89, 0.47, 0.76}, {0.5, 0.5, 0.5}};
}  // namespace palette

/// The value maps' colour map (viridis, linear between 11 stops): t in
/// [0, 1], clamped; dark purple at 0, yellow at 1.
Rgb viridis(double t);

}  // namespace rbfnav
