// The README's "Use as a library" program, third part: rbfnav::figures.
// A short run and its figures. Exits non-zero if a figure is missing or
// empty.
//   usage: consumer_figures MAP_FILE
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/experiment/run_outputs.hpp"
#include "rbfnav/figures/run_figures.hpp"
#include "rbfnav/world/map_loader.hpp"

int main(int argc, char** argv) {
  using namespace rbfnav;
  if (argc != 2) return 2;
  const MapSpec map = load_map(argv[1]);
  ExperimentOptions options = preset_options("default");
  options.epochs = 5;
  validate(options);
  const auto dir = std::filesystem::temp_directory_path() / "rbfnav_consumer_figures";
  std::filesystem::remove_all(dir);
  run_training(map, make_network_structure(map, options), options, dir.string());
  const std::vector<std::string> figures = write_run_figures(load_run_outputs(dir.string()), dir.string());
  for (const std::string& f : figures)
    if (std::filesystem::file_size(f) < 1000) return 1;
  std::printf("5-epoch run in %s: %zu figure files\n", dir.c_str(), figures.size());
  std::filesystem::remove_all(dir);
  return figures.empty() ? 1 : 0;
}
