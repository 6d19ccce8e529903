// The README's "Use as a library" program, first part: rbfnav::engine alone.
// Load a map, build a network, evaluate V at a batch of points, learn a few
// epochs, evaluate the greedy policy. Exits non-zero unless the learned
// policy reaches the target from at least 0.9 of the evaluation starts and
// from 0.2 more of them than the network before learning did (the same
// starts): a run that learned nothing fails.
//   usage: consumer_engine MAP_FILE
#include <cstdio>
#include <vector>

#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/scoring/evaluation.hpp"
#include "rbfnav/world/map_loader.hpp"

int main(int argc, char** argv) {
  using namespace rbfnav;
  if (argc != 2) return 2;
  const MapSpec map = load_map(argv[1]);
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

  const EvalSummary before = evaluate(learner.network(), map, options, /*seed=*/1000);
  int reached = 0;
  for (int epoch = 0; epoch < 30; ++epoch) reached += learner.run_epoch().reached;
  const EvalSummary s = evaluate(learner.network(), map, options, /*seed=*/1000);
  std::printf("before learning: greedy success %.2f, path ratio %.3f\n", before.success_rate,
              before.mean_path_ratio);
  std::printf("30 epochs: %d reached; greedy success %.2f, path ratio %.3f\n", reached, s.success_rate,
              s.mean_path_ratio);
  return s.success_rate >= 0.9 && s.success_rate >= before.success_rate + 0.2 ? 0 : 1;
}
