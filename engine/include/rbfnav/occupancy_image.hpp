// Greyscale images of occupancy maps: binary or ASCII PGM (P5, P2; 8 or 16
// bits) and PNG (grey, grey + alpha, RGB, RGBA; via libpng).
//
// Thread safety: reentrant.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rbfnav {

/// One image as ROS map_server sees it: per pixel the average of its colour
/// channels scaled to 0..255, and its alpha (255 where the image has none).
/// Row 0 is the top row of the image. width and height in pixels.
struct OccupancyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> value;  ///< width * height, row-major
  std::vector<std::uint8_t> alpha;  ///< width * height, row-major
};

/// Reads a PGM or PNG (chosen by content, not name). Throws InputError
/// naming the file on anything unreadable or malformed.
OccupancyImage read_occupancy_image(const std::string& path);

}  // namespace rbfnav
