// A sweep's definition in a YAML file (`rbfnav sweep --config FILE`):
//
//   map: env1                  as --map (default env1)
//   preset: default            as --preset
//   epochs: 50                 as --epochs (default: the preset's)
//   seeds: 1-8                 "A-B", "A", or [A, B]
//   parameters:                any key of `rbfnav params`, as --set
//     learner.eta: 0.5
//   grid:                      axes of the parameter grid, as --grid
//     learner.lambda: [0, 0.9]
//
// An unknown key, a bad value or a parameter that does not exist is an
// InputError naming the file and line.
//
// Thread safety: reentrant.
#pragma once

#include <string>

#include "rbfnav/experiment/sweep.hpp"

namespace rbfnav {

/// Reads a sweep file (see above); throws InputError naming the file and line.
SweepSpec load_sweep_config(const std::string& path);

}  // namespace rbfnav
