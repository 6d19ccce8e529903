// Experiment files: one run's map and every parameter in YAML
// (`rbfnav train --config FILE`), and the effective configuration every
// run writes into its output folder as config.yaml, from which it can be
// repeated exactly:
//
//   map: /path/to/env1.map     as --map
//   preset: default            the defaults the parameters start from
//   epochs: 50
//   seed: 1
//   parameters:                any key of `rbfnav params`
//     learner.eta: 0.5
//
// An unknown key, a bad value or a parameter that does not exist is an
// InputError naming the file and line.
//
// Thread safety: the functions are reentrant (no shared state).
#pragma once

#include <string>
#include <vector>

#include "rbfnav/learning/options.hpp"

namespace rbfnav {

struct ExperimentConfig {
  /// As written: a short name or a path, as load_map takes it.
  std::string map = "env1";
  ExperimentOptions options;  ///< validated
};

/// Reads an experiment file. Throws InputError naming the file (and line,
/// where one applies) for anything wrong, including a value validate() refuses.
ExperimentConfig load_experiment_config(const std::string& path);

/// config.yaml's text: the map and every parameter's effective value. map:
/// as load_map takes it (a run writes MapSpec::path).
std::string experiment_config_yaml(const std::string& map, const ExperimentOptions& options);

}  // namespace rbfnav
