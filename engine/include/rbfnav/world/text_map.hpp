// rbfnav's plain-text map format (".map" under maps/; the README documents it):
//
//   # comment (anywhere after '#')
//   name    env1                   optional, one word
//   bounds  X0 Y0 X1 Y1            required, once: the walls of the world
//   target  X Y                    required, once: free, inside the bounds
//   rect    X0 Y0 X1 Y1            axis-aligned rectangle, X0 < X1, Y0 < Y1
//   circle  X Y R                  disc, R > 0
//   polygon X1 Y1 X2 Y2 X3 Y3 ...  simple polygon, >= 3 vertices, any shape
//
// One directive per line, numbers separated by spaces or tabs, CRLF accepted.
//
// Thread safety: reentrant; the MapSpec returned is immutable.
#pragma once

#include <memory>
#include <string>

#include "rbfnav/world/map_spec.hpp"
#include "rbfnav/world/vector_world.hpp"

namespace rbfnav {

/// Parses map text; `source` names it in error messages. Throws InputError
/// ("SOURCE:LINE: what is wrong") on any malformed line, a missing bounds or
/// target, or a target that is blocked.
MapSpec parse_text_map(const std::string& text, const std::string& source);

/// Reads and parses a map file. Throws InputError if it cannot be read.
MapSpec load_text_map(const std::string& path);

}  // namespace rbfnav
