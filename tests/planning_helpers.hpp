// Helpers of the planner tests: shipped maps, and a greedy rollout of a copy
// of a network (no learning) from one start.
#pragma once

#include <string>

#include "rbfnav/learning/learner.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav::testing {

inline MapSpec shipped_map(const std::string& name) {
  return load_text_map(std::string(RBFNAV_TEST_MAPS_DIR) + "/" + name + ".map");
}

/// A greedy rollout of a copy of net from start (the network is left as it
/// is): at most 20000 simulation steps and a path of 200, reflexes seeded 1.
inline EpisodeStats greedy_rollout(const PrbfNetwork& net, const MapSpec& map, const ExperimentOptions& o,
                                   Vec2 start) {
  PrbfNetwork copy = net;
  Rng rng(1);
  return run_episode(copy, map, o, start, /*learn=*/false, EpisodeLimits{20000, 200.0}, rng, nullptr);
}

}  // namespace rbfnav::testing
