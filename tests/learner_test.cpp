// The learner end to end: determinism, the stuck case of env3, and learning
// itself on env1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rbfnav/scoring/evaluation.hpp"
#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/sensed_graph_planner.hpp"
#include "rbfnav/world/text_map.hpp"
#include "file_helpers.hpp"

namespace rbfnav {

static MapSpec shipped(const char* name) {
  return load_text_map(std::string(RBFNAV_TEST_MAPS_DIR) + "/" + name + ".map");
}

namespace {

using testing::slurp;

TEST(Learner, RecordedEpochs) {
  EXPECT_EQ(recorded_epochs(50), (std::vector<int>{0, 10, 20, 49}));
  EXPECT_EQ(recorded_epochs(500), (std::vector<int>{0, 10, 20, 50, 100, 200, 499}));
  EXPECT_EQ(recorded_epochs(1), (std::vector<int>{0}));
}

TEST(Learner, SameSeedGivesByteIdenticalOutputs) {
  const MapSpec map = shipped("env2");
  for (const char* preset : {"paper", "model-free", "mapping"}) {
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
    const CandidateChoice c = reachable.choose(net, RangeSensor(map.world, o.sensor), inside, ws);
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

// A learning episode's path (learner.path_replay's input): inside the U of
// env3 the stuck detector fires, and each escape is a break; between two
// breaks the transitions chain (each starts where the one before ended),
// across one they do not (the escape drove the robot on).
TEST(Learner, LearningPathBreaksAtEachEscape) {
  const MapSpec map = shipped("env3");
  const ExperimentOptions o = preset_options("paper");
  PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
  const RangeSensor sensor(map.world, o.sensor);
  Rng rng(1);
  int escapes = 0;
  std::size_t chained = 0, transitions = 0;
  for (int episode = 0; episode < 4; ++episode) {
    LearningPath path;
    const EpisodeStats s = run_episode(net, sensor, map.target, o, {12.95, 10.0}, true, {20000, 2000.0}, rng,
                                       nullptr, nullptr, nullptr, nullptr, &path);
    escapes += s.escapes;
    ASSERT_EQ(path.breaks.size(), static_cast<std::size_t>(s.escapes)) << "episode " << episode;
    EXPECT_TRUE(std::is_sorted(path.breaks.begin(), path.breaks.end()));
    if (!path.breaks.empty()) {
      EXPECT_LE(path.breaks.back(), path.transitions.size());
    }
    EXPECT_LE(path.transitions.size(), static_cast<std::size_t>(s.learning_steps) + 1);
    std::size_t b = 0;
    for (std::size_t k = 1; k < path.transitions.size(); ++k) {
      for (; b < path.breaks.size() && path.breaks[b] < k; ++b) {}
      const bool broken = b < path.breaks.size() && path.breaks[b] == k;
      const Vec2 end = path.transitions[k - 1].to, from = path.transitions[k].from;
      EXPECT_EQ(end.x == from.x && end.y == from.y, !broken) << "episode " << episode << ", transition " << k;
      chained += !broken;
    }
    transitions += path.transitions.size();
  }
  // Measured: 7 escapes, 4,154 transitions, 4,143 of them chained.
  EXPECT_GE(escapes, 2);
  EXPECT_GT(chained, transitions / 2);
}

}  // namespace
}  // namespace rbfnav

namespace rbfnav {
namespace {

// Model-free TD: after 50 epochs on env1 the greedy rollouts reach the
// target within the budget from >= 99% of 100 seeded random starts, with
// fewer reflexes than the initial policy (which runs into the wall), and
// paths at most 1.15 times the straight line (issue 19's target; measured
// 1.113-1.134 with network.init_detour 2, the preset's since stop 30;
// 1.10-1.12 with 1; success 1.00). The control: the same runs with eta 1e-6 (TD all
// but off) stay where the initial policy was (measured: 0.50 success for
// each seed, path / straight line 1.58).
TEST(Learner, ModelFreeTdLearnsEnv1In50Epochs) {
  const MapSpec map = shipped("env1");
  for (std::uint64_t seed : {1, 2, 3}) {
    double success[2];
    for (const double eta : {0.5, 1e-6}) {
      ExperimentOptions o = preset_options("model-free");
      o.seed = seed;
      o.epochs = 50;
      o.learner.eta = eta;
      Learner learner(map, make_network_structure(map, o), o);
      const PrbfNetwork initial = learner.network();
      for (int e = 0; e < o.epochs; ++e) learner.run_epoch();
      const EvalSummary before = evaluate(initial, map, o, 1000);
      const EvalSummary after = evaluate(learner.network(), map, o, 1000);
      EXPECT_EQ(after.starts, 100);
      success[eta < 0.1] = after.success_rate;
      std::printf("model-free env1 seed %llu eta %g: success %.2f path ratio %.3f path/straight %.3f reflexes %.2f\n",
                  static_cast<unsigned long long>(seed), eta, after.success_rate, after.mean_path_ratio,
                  after.mean_straight_ratio, after.mean_reflexes);
      if (eta < 0.1) continue;
      EXPECT_GE(after.success_rate, 0.99) << "seed " << seed;
      EXPECT_LE(after.mean_straight_ratio, 1.15) << "seed " << seed;
      EXPECT_LT(after.mean_reflexes, before.mean_reflexes) << "seed " << seed;
      EXPECT_LT(before.success_rate, 0.8) << "seed " << seed;  // the wall holds the initial policy
      EXPECT_LT(after.mean_path_ratio, 1.3) << "seed " << seed;
    }
    EXPECT_LT(success[1], 0.7) << "seed " << seed << ": eta 1e-6 learned too";
    EXPECT_GT(success[0], success[1] + 0.25) << "seed " << seed;
  }
}

// Mapping: the occupancy map the range sensor builds, planned on, gives
// env1's rollouts near-shortest paths (path ratio <= 1.05, measured
// 1.042-1.043 over the seeds) with almost no reflexes after 50 epochs. The
// control: the same runs with graph planning off (TD alone on the same
// lattice) miss those thresholds on every seed (measured path ratios 1.063,
// 1.077, 1.056; 0.96 success on seed 2).
TEST(Learner, MappingPlansEnv1ToNearShortestPaths) {
  const MapSpec map = shipped("env1");
  int passed_off = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    for (const bool planning : {true, false}) {
      ExperimentOptions o = preset_options("mapping");
      o.seed = seed;
      o.epochs = 50;
      o.learner.graph_planning = planning;
      Learner learner(map, make_network_structure(map, o), o);
      for (int e = 0; e < o.epochs; ++e) learner.run_epoch();
      const EvalSummary after = evaluate(learner.network(), map, o, 1000);
      std::printf("mapping env1 seed %llu planning %d: success %.2f path ratio %.3f path/straight %.3f reflexes %.2f\n",
                  static_cast<unsigned long long>(seed), planning ? 1 : 0, after.success_rate, after.mean_path_ratio,
                  after.mean_straight_ratio, after.mean_reflexes);
      const bool near_shortest =
          after.success_rate >= 0.99 && after.mean_path_ratio <= 1.05 && after.mean_reflexes <= 0.1;
      if (!planning) {
        passed_off += near_shortest;
        continue;
      }
      EXPECT_TRUE(near_shortest) << "seed " << seed;
    }
  }
  EXPECT_EQ(passed_off, 0) << "planning off gave near-shortest paths too";
}

// A target in a corner (walls left of it and below it, 0.5 away): the
// planner values the step into a target in sight, discounted by its length,
// and writes V_T into the target's neuron again after every epoch (the online
// update of the step into the target, bootstrapping from V there, sank it
// epoch after epoch: den312d gave 169 against 250, V's peak 1.2 units off the
// target); the robot takes that step (learner.target_candidate). Without the
// step the robot circles a target it cannot aim at: the candidates toward
// the walls are not reachable, the others overshoot. (Measured: success
// 1.00 on each seed with the step, path ratio 1.078-1.079; without it 0.78,
// 0.68, 0.64, path ratio 1.26-1.38.)
TEST(Learner, MappingReachesATargetInACorner) {
  const MapSpec map = parse_text_map(
      "name corner\nbounds 0 0 12 12\ntarget 2.5 6.5\nrect 0 0 2 12\nrect 2 7 3 8\nrect 6 3 7 9\n", "corner");
  for (const bool step : {true, false}) {
    double success = 0.0;
    for (std::uint64_t seed : {1, 2, 3}) {
      ExperimentOptions o = preset_options("mapping");
      o.seed = seed;
      o.eval.starts = 50;
      o.learner.target_candidate = step;
      Learner learner(map, make_network_structure(map, o), o);
      for (int e = 0; e < 30; ++e) learner.run_epoch();
      const PrbfNetwork& net = learner.network();
      EXPECT_DOUBLE_EQ(net.y(net.structure().layout().target_index()),
                       o.learner.reward_target / (1.0 - o.learner.gamma))
          << "seed " << seed;
      const EvalSummary after = evaluate(net, map, o, 1000);
      std::printf("corner target seed %llu target_candidate %d: success %.2f path ratio %.3f\n",
                  static_cast<unsigned long long>(seed), step ? 1 : 0, after.success_rate, after.mean_path_ratio);
      success += after.success_rate / 3.0;
    }
    if (step)
      EXPECT_GE(success, 0.99);
    else
      EXPECT_LE(success, 0.95) << "the corner target is reached without the target step too";
  }
}

// The plan after the last epoch: with plans never due during training
// (learner.replan_steps_per_node far beyond the steps made), nothing is
// planned until finish_training() plans every node sensed, writes the plan
// into the network and sets the clock; a second call has nothing new. (What
// it changes in learning figures, measured: lak303d 10 seeds success
// 0.975 -> 0.980, Berlin_0_256 path ratio 1.112 -> 1.105; docs/learning.md.)
TEST(Learner, FinishTrainingPlansWhatWasSensedSinceTheLastPlan) {
  const MapSpec map = shipped("env3");
  ExperimentOptions o = preset_options("mapping");
  o.seed = 1;
  o.learner.replan_steps_per_node = 1e9;
  o.learner.exploit_final_plan = false;  // (below: the exploit plan)
  Learner learner(map, make_network_structure(map, o), o);
  for (int e = 0; e < 10; ++e) learner.run_epoch();
  const SensedGraphPlanner& g = *learner.graph_planner();
  ASSERT_TRUE(g.last_plan().empty());
  ASSERT_GT(g.nodes(), 500u);
  const std::vector<double> online(learner.network().ys().begin(), learner.network().ys().end());
  EXPECT_EQ(learner.finish_training(), g.nodes());
  EXPECT_GE(g.last_plan().size(), g.nodes());  // (with the cells behind walls)
  EXPECT_EQ(g.clock().changes_at_plan, g.changes());
  const std::vector<double> planned(learner.network().ys().begin(), learner.network().ys().end());
  std::size_t moved = 0;
  for (std::size_t k = 0; k < online.size(); ++k) moved += online[k] != planned[k];
  EXPECT_GT(moved, g.nodes() / 2) << "the plan was not written into the network";
  EXPECT_EQ(learner.finish_training(), 0u);
  const std::vector<double> again(learner.network().ys().begin(), learner.network().ys().end());
  EXPECT_EQ(again, planned);
  // With plans at their cadence, the last epoch's plan may leave nothing new.
  ExperimentOptions d = preset_options("mapping");
  d.learner.exploit_final_plan = false;
  Learner cadence(map, make_network_structure(map, d), d);
  for (int e = 0; e < 30; ++e) cadence.run_epoch();
  const bool news = cadence.graph_planner()->changes() > cadence.graph_planner()->clock().changes_at_plan;
  EXPECT_EQ(cadence.finish_training() > 0, news);
  // The mapping preset's exploit plan comes every time (it is not the
  // learning plan, whatever the map's news), the same twice over.
  ExperimentOptions x = preset_options("mapping");
  Learner exploit(map, make_network_structure(map, x), x);
  for (int e = 0; e < 30; ++e) exploit.run_epoch();
  EXPECT_GT(exploit.finish_training(), 0u);
  const std::vector<double> first(exploit.network().ys().begin(), exploit.network().ys().end());
  EXPECT_GT(exploit.finish_training(), 0u);
  EXPECT_EQ(std::vector<double>(exploit.network().ys().begin(), exploit.network().ys().end()), first);
}

// A safety check, not a learning claim: model-free TD (no planner, which
// would set the values back every epoch and hide a divergence) on env3's
// lattice of 0.5 keeps V within 1.5 V_T, V_T = r_p / (1 - gamma) the value
// of a straight path into the target, over 500 epochs, and the policy keeps
// working: success >= 0.9 (measured 1.00 on each seed, path ratio
// 1.06-1.09), which fails without TD (learner.eta 1e-6: 0.72 on each seed,
// path ratio 1.28). (Accumulating traces stayed bounded too in these runs, at
// most 252: the bound is not evidence for replacing traces.)
TEST(Learner, ModelFreeStaysBoundedOnEnv3) {
  const MapSpec map = shipped("env3");
  for (std::uint64_t seed : {1, 2, 3}) {
    ExperimentOptions o = preset_options("model-free");
    o.seed = seed;
    o.network.lattice_spacing = 0.5;
    o.network.sigma_negative = 0.25;
    const double v_t = o.learner.reward_target / (1 - o.learner.gamma);
    Learner learner(map, make_network_structure(map, o), o);
    double largest = 0.0;
    for (int e = 0; e < 500; ++e) {
      learner.run_epoch();
      largest = std::max(largest, learner.network().max_abs_y());
    }
    EXPECT_LE(largest, 1.5 * v_t) << "seed " << seed;
    EXPECT_GE(evaluate(learner.network(), map, o, 1000).success_rate, 0.9) << "seed " << seed;
  }
}

}  // namespace
}  // namespace rbfnav

namespace rbfnav {
namespace {

// learner.reflex_backup: a wall across the way to the target, with a gap at
// the top, and a robot that heads into it (reachable candidates off). Its
// reflexes at the wall's face lower V there (the optimistic start values
// rise toward the target, through the wall), and a run without a reflex is
// untouched by the key.
TEST(Learner, ReflexBackupLowersVWhereTheRobotBumped) {
  const MapSpec walled =
      parse_text_map("name walled\nbounds 0 0 20 10\ntarget 17 5\nrect 9 0 10 8\n", "walled");
  const auto wall_face = [](const PrbfNetwork& net) {
    EvalWorkspace ws;
    double sum = 0.0;
    for (double y = 1.0; y <= 7.0; y += 0.5) sum += net.value({9.3, y}, ws);
    return sum / 13.0;
  };
  const auto one_episode = [](const MapSpec& map, double reflex_backup, EpisodeStats* stats) {
    ExperimentOptions o = preset_options("model-free");
    o.learner.reflex_backup = reflex_backup;
    o.learner.reachable_candidates = false;  // so that it runs into the wall
    o.learner.reflex_free_candidates = false;
    validate(o);
    PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
    Rng rng(3);
    *stats = run_episode(net, map, o, {3.0, 5.0}, true, {20000, 2000.0}, rng, nullptr);
    return net;
  };
  EpisodeStats off, on;
  const PrbfNetwork without = one_episode(walled, 0.0, &off);
  const PrbfNetwork with = one_episode(walled, 1.0, &on);
  ASSERT_GT(off.reflexes, 0);
  ASSERT_GT(on.reflexes, 0);
  // Measured: 228.90 against 230.06 (13 and 15 reflexes). Small by design:
  // the backup's target, r_n + gamma V(where it bounced), is only a step's
  // discount below V there.
  EXPECT_LT(wall_face(with), wall_face(without) - 0.5);
  // No wall in the way: no reflex, and the key changes nothing.
  const MapSpec open = parse_text_map("name open\nbounds 0 0 20 10\ntarget 17 5\n", "open");
  EpisodeStats a, b;
  const PrbfNetwork plain = one_episode(open, 0.0, &a);
  const PrbfNetwork keyed = one_episode(open, 1.0, &b);
  ASSERT_EQ(a.reflexes, 0);
  EXPECT_TRUE(std::equal(plain.ys().begin(), plain.ys().end(), keyed.ys().begin()));
}

}  // namespace
}  // namespace rbfnav
