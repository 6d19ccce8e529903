// ROS map_server occupancy maps: a YAML file naming an image (PGM or PNG)
// and how to read it.
//
//   image: depot.pgm           relative to the YAML file's folder
//   resolution: 0.05           metres per pixel: the cell size
//   origin: [x, y, yaw]        map pose of the image's lower-left pixel; yaw 0
//   negate: 0                  1: white is occupied
//   occupied_thresh: 0.65      p > this: occupied
//   free_thresh: 0.196         p < this: free
//   mode: trinary              trinary (default), scale or raw
//
// p = (255 - v) / 255 for pixel value v (v / 255 if negated), as map_server
// computes it. A cell is free only if p < free_thresh (raw: v < 100
// free_thresh); occupied and unknown cells, and transparent pixels, are
// blocked. Map coordinates are ROS's: metres, y up, so image row 0 is the
// grid's top row j = height - 1.
//
// Thread safety: reentrant; the loaded grid is immutable.
#pragma once

#include <memory>
#include <string>

#include "rbfnav/world/grid_world.hpp"

namespace rbfnav {

/// Loads a map_server YAML and its image. Throws InputError naming the YAML
/// file and line (or the image file) for bad YAML, a missing or bad key
/// (including a nonzero yaw), a missing image, or an unreadable one. The
/// caller shares ownership of the returned grid.
std::shared_ptr<const GridWorld> load_ros_map(const std::string& yaml_path);

}  // namespace rbfnav
