// The learner end to end: determinism, the stuck case of env3, and learning
// itself on env1.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rbfnav/evaluation.hpp"
#include "rbfnav/experiment.hpp"
#include "rbfnav/learner.hpp"
#include "rbfnav/text_map.hpp"

namespace rbfnav {

static MapSpec shipped(const char* name) {
  return load_text_map(std::string(RBFNAV_TEST_MAPS_DIR) + "/" + name + ".map");
}

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Learner, RecordedEpochs) {
  EXPECT_EQ(recorded_epochs(50), (std::vector<int>{0, 10, 20, 49}));
  EXPECT_EQ(recorded_epochs(500), (std::vector<int>{0, 10, 20, 50, 100, 200, 499}));
  EXPECT_EQ(recorded_epochs(1), (std::vector<int>{0}));
}

TEST(Learner, SameSeedGivesByteIdenticalOutputs) {
  const MapSpec map = shipped("env2");
  for (const char* preset : {"paper", "default"}) {
    ExperimentOptions o = preset_options(preset);
    o.epochs = 8;
    o.seed = 42;
    const auto base = std::filesystem::temp_directory_path() / ("rbfnav_det_" + std::string(preset));
    std::filesystem::remove_all(base);
    run_training(map, o, (base / "a").string());
    run_training(map, o, (base / "b").string());
    const std::string a = slurp(base / "a" / "metrics.csv");
    EXPECT_GT(a.size(), 100u);
    EXPECT_EQ(a, slurp(base / "b" / "metrics.csv")) << preset;
    EXPECT_EQ(slurp(base / "a" / "trajectories.csv"), slurp(base / "b" / "trajectories.csv"));
    EXPECT_EQ(slurp(base / "a" / "model.bin"), slurp(base / "b" / "model.bin"));
    // A different seed gives a different run.
    o.seed = 43;
    run_training(map, o, (base / "c").string());
    EXPECT_NE(a, slurp(base / "c" / "metrics.csv"));
    std::filesystem::remove_all(base);
  }
}

TEST(Learner, Env3TrapIsALocalMaximumOfTheInitialV) {
  // Inside the U of env3, against its closed end where the wall faces the
  // target squarely: every reachable candidate has a lower initial V than the
  // robot's own position, for both presets.
  const MapSpec map = shipped("env3");
  for (const char* preset : {"paper", "default"}) {
    const ExperimentOptions o = preset_options(preset);
    const PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
    const Vec2 inside{12.95, 10.0};
    ASSERT_FALSE(map.world->blocked(inside));
    EvalWorkspace ws;
    const CandidateSearch reachable(o.learner.candidates, o.search_radius(), true);
    const CandidateChoice c = reachable.choose(net, *map.world, inside, ws);
    ASSERT_TRUE(c.found);
    EXPECT_LT(c.value, net.value(inside, ws)) << preset;
    // And a greedy rollout from inside the cup, without the stuck detector,
    // does not get out within its budget.
    ExperimentOptions no_escape = o;
    no_escape.learner.escape_steps = 0;
    PrbfNetwork copy = net;
    Rng rng(1);
    const EpisodeStats s = run_episode(copy, map, no_escape, {10.0, 10.0}, false, {20000, 200.0}, rng, nullptr);
    EXPECT_FALSE(s.reached) << preset;
  }
}

}  // namespace
}  // namespace rbfnav

namespace rbfnav {
namespace {

// The bar: after 50 epochs on env1 with the default preset, greedy
// rollouts reach the target within the budget from >= 95% of 100 seeded
// random starts, with fewer reflexes than the initial policy; fixed seeds.
TEST(Learner, DefaultPresetLearnsEnv1In50Epochs) {
  const MapSpec map = shipped("env1");
  for (std::uint64_t seed : {1, 2, 3}) {
    ExperimentOptions o = preset_options("default");
    o.seed = seed;
    o.epochs = 50;
    Learner learner(map, make_network_structure(map, o), o);
    const PrbfNetwork initial = learner.network();
    for (int e = 0; e < o.epochs; ++e) learner.run_epoch();
    const EvalSummary before = evaluate(initial, map, o, 1000);
    const EvalSummary after = evaluate(learner.network(), map, o, 1000);
    EXPECT_EQ(after.starts, 100);
    EXPECT_GE(after.success_rate, 0.95) << "seed " << seed;
    EXPECT_LT(after.mean_reflexes, before.mean_reflexes) << "seed " << seed;
    // The initial policy runs into the wall: learning is what gets it round.
    EXPECT_LT(before.success_rate, 0.8) << "seed " << seed;
    EXPECT_LT(after.mean_path_ratio, 1.5) << "seed " << seed;
  }
}

// Accumulating traces grow to 1 / (1 - gamma lambda) where the robot
// circles; with eta 0.5 the updates then overshoot and V diverged (to 1e9 on
// env3, seed 2, in one measured run). The default's replacing traces keep an
// update's change of V within eta * delta: V stays bounded by the values of
// straight paths, V_T = r_p / (1 - gamma), and the policy keeps working.
TEST(Learner, DefaultPresetStaysBoundedOnEnv3) {
  const MapSpec map = shipped("env3");
  for (std::uint64_t seed : {1, 2, 3}) {
    ExperimentOptions o = preset_options("default");
    o.seed = seed;
    Learner learner(map, make_network_structure(map, o), o);
    for (int e = 0; e < 500; ++e) learner.run_epoch();
    const double v_t = o.learner.reward_target / (1 - o.learner.gamma);
    EXPECT_LE(learner.network().max_abs_y(), 1.5 * v_t) << "seed " << seed;
    EXPECT_GE(evaluate(learner.network(), map, o, 1000).success_rate, 0.9) << "seed " << seed;
  }
}

}  // namespace
}  // namespace rbfnav
