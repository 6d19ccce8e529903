// Greyscale images of occupancy maps: binary or ASCII PGM (P5, P2; 8 or 16
// bits) and PNG (grey, grey + alpha, RGB, RGBA; via libpng).
//
// Thread safety: reentrant.
#pragma once

#include <cstddef>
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

/// The most pixels an image may have: 2^28 (its value and alpha take 512 MiB;
/// a ROS map that large at 5 cm per pixel covers 819 km^2).
inline constexpr std::size_t kMaxImagePixels = std::size_t{1} << 28;

/// Reads a PGM or PNG (chosen by content, not name). Throws InputError
/// naming the file on anything unreadable or malformed, and on an image of
/// more than kMaxImagePixels pixels or whose declared size the file cannot
/// hold, before anything that size is allocated.
OccupancyImage read_occupancy_image(const std::string& path);

}  // namespace rbfnav
