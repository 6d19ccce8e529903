// Replay of the robot's own transitions (replay_memory.hpp,
// prioritized_replay.hpp): the memory's bound and index, its checkpoint,
// and what a replay phase does to V.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/parameters.hpp"
#include "rbfnav/learning/prioritized_replay.hpp"
#include "rbfnav/learning/replay_memory.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {
namespace {

const Lattice kLattice{{0.0, 0.0}, 1.0, 21, 11};  // centres at integer points, 0..20 x 0..10

TEST(ReplayMemory, KeepsOneTransitionPerCellAndDirectionTheNewest) {
  ReplayMemory m(kLattice, 16);
  m.add({{2.1, 3.0}, {3.1, 3.0}, 0.0, false});  // east from cell (2, 3)
  m.add({{1.9, 3.2}, {2.9, 3.2}, -0.1, false});  // east again from the same cell: replaces it
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m.transitions()[0].reward, -0.1);
  EXPECT_EQ(m.priorities()[0], ReplayMemory::kNew);
  m.add({{2.0, 3.0}, {2.0, 4.0}, 0.0, false});  // north from it: another direction
  m.add({{5.0, 3.0}, {6.0, 3.0}, 0.0, false});  // east from another cell
  EXPECT_EQ(m.size(), 3u);
  // However long the robot drives in one cell, at most `directions` entries.
  for (int k = 0; k < 1000; ++k) {
    const double a = 0.01 * k;
    m.add({{8.0, 8.0}, {8.0 + std::cos(a), 8.0 + std::sin(a)}, 0.0, false});
  }
  EXPECT_EQ(m.size(), 3u + 16u);
}

TEST(ReplayMemory, FindsTheTransitionsArrivingNearAPoint) {
  ReplayMemory m(kLattice, 8);
  m.add({{1.0, 1.0}, {2.0, 1.0}, 0.0, false});    // arrives at (2, 1)
  m.add({{9.0, 5.0}, {10.0, 5.0}, 0.0, false});   // arrives at (10, 5)
  m.add({{12.0, 5.0}, {11.0, 5.0}, 0.0, false});  // arrives at (11, 5)
  m.index_arrivals();
  std::vector<std::uint32_t> found;
  m.arrivals_within({10.4, 5.2}, 1.0, [&](std::uint32_t i) { found.push_back(i); });
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<std::uint32_t>{1, 2}));
  found.clear();
  m.arrivals_within({2.0, 1.0}, 0.4, [&](std::uint32_t i) { found.push_back(i); });
  EXPECT_EQ(found, (std::vector<std::uint32_t>{0}));
}

TEST(ReplayMemory, RoundTripsThroughItsBytesAndRefusesDamagedOnes) {
  ReplayMemory m(kLattice, 16);
  m.add({{1.25, 2.5}, {2.25, 2.5}, -0.1, false});
  m.add({{3.0, 3.0}, {3.5, 3.7}, 2.5, true});
  m.priorities()[0] = 0.125f;
  ReplayMemory back(kLattice, 16);
  back.restore(m.bytes());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.bytes(), m.bytes());
  EXPECT_TRUE(back.transitions()[1].target);
  EXPECT_EQ(back.priorities()[0], 0.125f);
  std::string cut = m.bytes();
  cut.pop_back();
  EXPECT_THROW(back.restore(cut), std::invalid_argument);
  std::string twice = m.bytes() + m.bytes();
  EXPECT_THROW(back.restore(twice), std::invalid_argument);  // the same cell and direction twice
}

// A corridor the robot drove once, west to east, into the target at (18, 5).
MapSpec corridor() {
  return parse_text_map("name corridor\nbounds 0 0 20 10\ntarget 18 5\nrect 0 6 20 10\nrect 0 0 20 4\n", "corridor");
}

TEST(PrioritizedReplay, CarriesTheTargetsValueBackAlongTheDrivenWay) {
  const MapSpec map = corridor();
  ExperimentOptions o = preset_options("model-free");
  o.learner.replay_budget = 1.0;
  validate(o);
  auto structure = make_network_structure(map, o);
  PrbfNetwork net(structure, std::vector<double>(structure->layout().size(), 0.0));  // V = 0: nothing learned
  ReplayMemory memory(structure->layout().lattice(), o.learner.replay_directions);
  for (int k = 2; k < 17; ++k) memory.add({{k + 0.0, 5.0}, {k + 1.0, 5.0}, 0.0, false});
  memory.add({{17.0, 5.0}, {17.9, 5.0}, o.learner.reward_target, true});
  EvalWorkspace ws;
  const auto v = [&](double x) { return net.value({x, 5.0}, ws); };
  ASSERT_EQ(v(3.0), 0.0);
  PrioritizedReplay replay(ReplayOptions::from(o, map.target));
  // Without a budget nothing moves.
  EXPECT_EQ(replay.run(net, memory, 0).backups, 0u);
  EXPECT_EQ(v(3.0), 0.0);
  const ReplayStats s = replay.run(net, memory, 20000);
  EXPECT_GT(s.backups, 16u);
  // V now falls off from the target along the corridor: positive all the way
  // back to where the robot started, increasing toward the target.
  double before = 0.0;
  for (double x = 3.0; x <= 16.0; x += 1.0) {
    EXPECT_GT(v(x), before) << "x = " << x;
    before = v(x);
  }
  EXPECT_GT(v(3.0), 0.5);
  // Never above a straight path's value, r_p / (1 - gamma) gamma^(d / R).
  for (double x = 3.0; x <= 17.0; x += 1.0)
    EXPECT_LE(v(x), 2.5 / (1 - o.learner.gamma) * std::pow(o.learner.gamma, (18.0 - x) / 1.0) + 1e-6) << x;
}

// learner.path_replay: in the corridor, with the preset's initial values
// (a path twice the straight line: below the true value of the straight
// corridor), an epoch that reached the target and one backward pass over
// its path raise V on the way it drove, toward V_T gamma^(d / R), more than
// the online updates alone did (measured: seed 2 starts at x = 9.41, 8
// learning steps; V at x = 10 213.21 -> 214.27; with the pass a no-op the
// test fails).
TEST(PathReplay, RaisesVAlongAnEpochThatReachedTheTarget) {
  const MapSpec map = corridor();
  const auto one_epoch = [&](int passes, EpisodeStats* s) {
    ExperimentOptions o = preset_options("model-free");
    o.seed = 2;
    o.learner.path_replay = passes;
    validate(o);
    Learner learner(map, make_network_structure(map, o), o);
    *s = learner.run_epoch();
    return learner.network();
  };
  EpisodeStats plain_stats, replayed_stats;
  const PrbfNetwork plain = one_epoch(0, &plain_stats);
  const PrbfNetwork replayed = one_epoch(1, &replayed_stats);
  ASSERT_TRUE(plain_stats.reached);
  // The same epoch (replay comes after it): the same path.
  EXPECT_EQ(plain_stats.learning_steps, replayed_stats.learning_steps);
  EXPECT_EQ(plain_stats.start.x, replayed_stats.start.x);
  EvalWorkspace ws;
  const double x0 = std::ceil(plain_stats.start.x);
  int higher = 0, points = 0;
  for (double x = x0; x <= 16.0; x += 1.0, ++points) higher += replayed.value({x, 5.0}, ws) > plain.value({x, 5.0}, ws) + 1e-9;
  ASSERT_GT(points, 2);
  EXPECT_EQ(higher, points) << "V raised at " << higher << " of " << points << " points from x = " << x0;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PrioritizedReplay, AStoppedRunResumesToTheSameOutputs) {
  namespace fs = std::filesystem;
  const MapSpec map = load_map(std::string(RBFNAV_TEST_MAPS_DIR) + "/env1.map");
  ExperimentOptions o = preset_options("model-free");
  o.epochs = 16;
  o.seed = 5;
  o.learner.replay_budget = 5.0;
  validate(o);
  const fs::path base = fs::temp_directory_path() / "rbfnav_replay_resume";
  fs::remove_all(base);
  run_training(map, o, (base / "whole").string());
  std::atomic<bool> stop{false};
  TrainControl control;
  control.stop = &stop;
  EXPECT_THROW(run_training(map, make_network_structure(map, o), o, (base / "stopped").string(),
                            [&](int epoch, const EpisodeStats&, double) { stop = epoch == 7; }, control),
               TrainingInterrupted);
  ASSERT_TRUE(fs::exists(base / "stopped" / "checkpoint.json"));
  EXPECT_NE(slurp(base / "stopped" / "checkpoint.json").find("\"replay\""), std::string::npos);
  resume_training((base / "stopped").string());
  for (const char* f : {"metrics.csv", "trajectories.csv", "value_after.csv", "model.bin"})
    EXPECT_EQ(slurp(base / "whole" / f), slurp(base / "stopped" / f)) << f;
  fs::remove_all(base);
}

}  // namespace
}  // namespace rbfnav
