// What a learning step costs under each preset, on real maps: learning
// steps per second over `Learner::run_epoch` alone (no evaluation, no
// output), a fresh learner per round, the presets' rounds interleaved so that
// a noisy machine slows them alike; the median of the rounds, and the
// median over rounds of each preset's rate over the paper preset's in the
// same round (issue 19's cost target: mapping at least a third of paper).
// One core. Prints one JSON object per map and preset.
//   usage: preset_cost_benchmark MAPS_DIR [ROUNDS [MAP [PRESET]]]
//   MAPS_DIR: the shared maps (../shared/maps): movingai/lak303d (200 epochs)
//   and movingai/Berlin_0_256 (300), the first goal of each scenario file as
//   the target; the shipped env1 and env3 (50 epochs) come from the source
//   tree. A map that is missing is skipped with a line on stderr.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/world/movingai_map.hpp"

using namespace rbfnav;

namespace {

struct Case {
  std::string name;
  std::string path;
  int epochs;
  bool scenario;  // MovingAI: the target is the scenario file's first goal
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Learning steps per second of one fresh run of `epochs` epochs.
double steps_per_second(const MapSpec& map, const ExperimentOptions& o, int epochs, long* steps_out) {
  Learner learner(map, make_network_structure(map, o), o);
  long steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int e = 0; e < epochs; ++e) steps += learner.run_epoch().learning_steps;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  *steps_out = steps;
  return static_cast<double>(steps) / s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: preset_cost_benchmark MAPS_DIR [ROUNDS [MAP [PRESET]]]\n");
    return 2;
  }
  const std::string shared = argv[1];
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 5;
  if (rounds < 1) {
    std::fprintf(stderr, "preset_cost_benchmark: ROUNDS must be >= 1, got '%s'\n", argv[2]);
    return 2;
  }
  const std::vector<Case> cases = {
      {"env1", std::string(RBFNAV_MAPS_DIR) + "/env1.map", 50, false},
      {"env3", std::string(RBFNAV_MAPS_DIR) + "/env3.map", 50, false},
      {"lak303d", shared + "/movingai/lak303d.map", 200, true},
      {"Berlin_0_256", shared + "/movingai/Berlin_0_256.map", 300, true},
  };
  const std::string only_map = argc > 3 ? argv[3] : "";
  std::vector<std::string> presets = {"paper", "model-free", "mapping"};
  if (argc > 4) presets = {argv[4]};
  for (const Case& c : cases) {
    if (!only_map.empty() && c.name != only_map) continue;
    if (!std::filesystem::is_regular_file(c.path)) {
      std::fprintf(stderr, "preset_cost_benchmark: skipping %s: no file %s\n", c.name.c_str(), c.path.c_str());
      continue;
    }
    MapSpec map = load_map(c.path);
    if (c.scenario) {
      const auto* grid = dynamic_cast<const GridWorld*>(map.world.get());
      map.target = scenario_goal_targets(c.path + ".scen", *grid, 1).at(0);
    }
    std::vector<std::vector<double>> rates(presets.size());
    std::vector<long> steps(presets.size(), 0);
    for (int r = 0; r < rounds; ++r)
      for (std::size_t p = 0; p < presets.size(); ++p) {
        ExperimentOptions o = preset_options(presets[p]);
        rates[p].push_back(steps_per_second(map, o, c.epochs, &steps[p]));
      }
    for (std::size_t p = 0; p < presets.size(); ++p) {
      std::vector<double> ratios;  // round by round: the pair ran back to back
      for (int r = 0; r < rounds; ++r) ratios.push_back(rates[p][r] / rates[0][r]);
      nlohmann::json j;
      j["map"] = c.name;
      j["epochs"] = c.epochs;
      j["preset"] = presets[p];
      j["rounds"] = rounds;
      j["learning_steps"] = steps[p];
      j["steps_per_second"] = rates[p];
      j["median_steps_per_second"] = median(rates[p]);
      j["ratio_to_paper"] = median(ratios);
      std::printf("%s\n", j.dump().c_str());
      std::fflush(stdout);
    }
  }
}
