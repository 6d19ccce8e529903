// A learned network on disk, in a run's output folder:
//   model.json  the map file, every parameter (key -> value), the neuron count
//               and a checksum of model.bin
//   model.bin   the y values, little-endian IEEE doubles, neuron order
// The structure (centres, index) is rebuilt from the map and parameters, so
// the files hold only the run's own state.
//
// Thread safety: reentrant; concurrent saves need distinct folders.
#pragma once

#include <string>

#include "rbfnav/learning/options.hpp"
#include "rbfnav/network/prbf_network.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {

/// Writes model.json and model.bin into dir (atomically, each). dir must
/// exist; throws std::runtime_error if a file cannot be written.
void save_model(const std::string& dir, const MapSpec& map, const ExperimentOptions& options,
                const PrbfNetwork& net);

/// map: the map model.json names, loaded again; network: its own structure,
/// rebuilt from map and options.
struct LoadedModel {
  MapSpec map;
  ExperimentOptions options;
  PrbfNetwork network;
};

/// Reads a model saved by save_model. Throws InputError naming the file and
/// what is wrong (missing, malformed, checksum or size mismatch), or
/// OptionError for a parameter validate() refuses.
LoadedModel load_model(const std::string& dir);

}  // namespace rbfnav
