// The README's "Use as a library" program, second part: rbfnav::experiments.
// A short run into a folder as `rbfnav train` makes it, read back. Exits
// non-zero if the run's files do not hold its epochs.
//   usage: consumer_experiments MAP_FILE
#include <cstdio>
#include <filesystem>

#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/experiment/run_outputs.hpp"
#include "rbfnav/world/map_loader.hpp"

int main(int argc, char** argv) {
  using namespace rbfnav;
  if (argc != 2) return 2;
  const MapSpec map = load_map(argv[1]);
  ExperimentOptions options = preset_options("default");
  options.epochs = 10;
  validate(options);
  const auto dir = std::filesystem::temp_directory_path() / "rbfnav_consumer_run";
  std::filesystem::remove_all(dir);
  run_training(map, make_network_structure(map, options), options, dir.string());
  const RunOutputs run = load_run_outputs(dir.string());
  std::printf("10-epoch run in %s: %zu epochs of metrics\n", dir.c_str(), run.metrics.size());
  std::filesystem::remove_all(dir);
  return run.metrics.size() == 10 ? 0 : 1;
}
