// Neurons deep inside obstacles left out (network.prune_deep_obstacles):
// the pruned lattice's index finds the same neurons as a KD-tree over the
// kept centres, and learning on a grid map is unchanged, bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/base/rng.hpp"

namespace rbfnav {
namespace {

// 40 x 40 cells with a 26 x 26 block: its middle is deeper than R + cutoff.
MapSpec block_map() {
  const int n = 40;
  std::vector<std::uint8_t> b(n * n, 0);
  for (int j = 7; j < 33; ++j)
    for (int i = 7; i < 33; ++i) b[j * n + i] = 1;
  return {"block", "", std::make_shared<const GridWorld>(n, n, 1.0, Vec2{0, 0}, std::move(b)), Vec2{2.5, 2.5}};
}

TEST(Pruning, LeavesOutOnlyNeuronsDeepInside) {
  const MapSpec m = block_map();
  ExperimentOptions o = preset_options("default");
  o.network.lattice_spacing = 1.0;  // the counts below are for one neuron per cell and sigma 0.5 / 1
  o.network.sigma_negative = 0.5;
  const auto full = make_network_structure(m, o);
  o.network.prune_deep_obstacles = true;
  const auto pruned = make_network_structure(m, o);
  EXPECT_EQ(full->layout().size(), 41u * 41u + 1u);
  const std::size_t dropped = full->layout().size() - pruned->layout().size();
  EXPECT_GT(dropped, 50u);   // the middle of the block
  EXPECT_LT(dropped, 400u);  // never near its edges
  const double depth = o.search_radius() + full->cutoff();
  for (std::size_t k = 0; k < pruned->layout().size(); ++k) {
    const Vec2 c = pruned->layout().centre(k);
    EXPECT_LE(m.world->obstacle_depth_lower_bound(c), depth);
  }
  EXPECT_FALSE(pruned->layout().complete());
  EXPECT_EQ(pruned->layout().centre(pruned->layout().target_index()), m.target);
}

TEST(Pruning, LatticeIndexAgreesWithKdTreeOnThePrunedLayout) {
  const MapSpec m = block_map();
  ExperimentOptions o = preset_options("default");
  o.network.prune_deep_obstacles = true;
  const auto lattice = make_network_structure(m, o);
  o.network.index = IndexKind::KdTree;
  const auto tree = make_network_structure(m, o);
  Rng rng(2, 0);
  std::vector<Neighbour> a, b;
  for (int t = 0; t < 500; ++t) {
    const Vec2 p{rng.uniform(-1, 41), rng.uniform(-1, 41)};
    const double r = rng.uniform(0.1, 8.0);
    lattice->index().radius_query(p, r * r, a);
    tree->index().radius_query(p, r * r, b);
    std::set<std::uint32_t> sa, sb;
    for (const auto& n : a) sa.insert(n.index);
    for (const auto& n : b) sb.insert(n.index);
    EXPECT_EQ(sa, sb) << p.x << "," << p.y << " r " << r;
    // Nearest: the same distance (ties may pick either).
    const std::uint32_t na = lattice->index().nearest(p), nb = tree->index().nearest(p);
    EXPECT_DOUBLE_EQ(norm_sq(lattice->layout().centre(na) - p), norm_sq(tree->layout().centre(nb) - p));
  }
}

TEST(Pruning, LearningIsUnchangedBitForBit) {
  const MapSpec m = block_map();
  ExperimentOptions o = preset_options("default");
  o.seed = 4;
  std::vector<std::vector<EpisodeStats>> runs;
  std::vector<std::vector<double>> ys;
  for (const auto& [prune, index] : {std::pair{false, IndexKind::Lattice}, std::pair{true, IndexKind::Lattice},
                                     std::pair{true, IndexKind::KdTree}}) {
    o.network.prune_deep_obstacles = prune;
    o.network.index = index;
    validate(o);
    Learner learner(m, make_network_structure(m, o), o);
    std::vector<EpisodeStats> stats;
    for (int e = 0; e < 30; ++e) stats.push_back(learner.run_epoch());
    runs.push_back(stats);
    // y of the kept neurons, in lattice order (the pruned ones stay at their
    // initial value in the full network: compare those kept).
    const NeuronLayout& l = learner.network().structure().layout();
    std::vector<double> y;
    for (std::size_t k = 0; k < l.size(); ++k)
      if (m.world->obstacle_depth_lower_bound(l.centre(k)) <= o.search_radius() + learner.network().structure().cutoff())
        y.push_back(learner.network().ys()[k]);
    ys.push_back(y);
  }
  int reached = 0;
  for (std::size_t r = 1; r < runs.size(); ++r)
    for (std::size_t e = 0; e < runs[0].size(); ++e) {
      EXPECT_EQ(runs[r][e].learning_steps, runs[0][e].learning_steps) << "run " << r << " epoch " << e;
      EXPECT_EQ(runs[r][e].path_length, runs[0][e].path_length) << "run " << r << " epoch " << e;
      EXPECT_EQ(runs[r][e].reached, runs[0][e].reached);
      reached += runs[r][e].reached;
    }
  EXPECT_GT(reached, 20);
  EXPECT_EQ(ys[1], ys[0]);
  EXPECT_EQ(ys[2], ys[0]);
}

}  // namespace
}  // namespace rbfnav
