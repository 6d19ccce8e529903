// The README's "Use as a library" program: load a map, build a network,
// evaluate V at a batch of points, learn a few epochs, evaluate the greedy
// policy; then a whole run into a folder and its figures (rbfnav::figures).
// Exits non-zero if learning did not reach the target or a figure is missing.
#include <cstdio>
#include <filesystem>
#include <vector>

#include "rbfnav/scoring/evaluation.hpp"
#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/figures/run_figures.hpp"

int main(int argc, char** argv) {
  using namespace rbfnav;
  const MapSpec map = load_map(argc > 1 ? argv[1] : "env1");
  ExperimentOptions options = preset_options("default");
  validate(options);
  // The immutable part (centres, index), shareable by many runs.
  auto structure = make_network_structure(map, options);
  Learner learner(map, structure, options);

  const std::vector<Vec2> points{{1, 1}, {10, 10}, {18, 18}};
  std::vector<double> v(points.size());
  EvalWorkspace ws;  // scratch, one per thread
  learner.network().values(points, v, ws);
  std::printf("%zu neurons; V before learning: %.3f %.3f %.3f\n", learner.network().size(), v[0], v[1], v[2]);

  int reached = 0;
  for (int epoch = 0; epoch < 30; ++epoch) reached += learner.run_epoch().reached;
  const EvalSummary s = evaluate(learner.network(), map, options, /*seed=*/1000);
  std::printf("30 epochs: %d reached; greedy success %.2f, path ratio %.3f\n", reached, s.success_rate,
              s.mean_path_ratio);
  if (s.success_rate <= 0.5) return 1;

  // A run as `rbfnav train` makes it, and its figures.
  const auto dir = std::filesystem::temp_directory_path() / "rbfnav_consumer_run";
  std::filesystem::remove_all(dir);
  options.epochs = 10;
  run_training(map, structure, options, dir.string());
  const std::vector<std::string> figures = write_run_figures(load_run_outputs(dir.string()), dir.string());
  for (const std::string& f : figures)
    if (std::filesystem::file_size(f) < 1000) return 1;
  std::printf("10-epoch run in %s: %zu figure files\n", dir.c_str(), figures.size());
  std::filesystem::remove_all(dir);
  return 0;
}
