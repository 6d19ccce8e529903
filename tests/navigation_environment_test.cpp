// The robot as a step-by-step environment (navigation_environment.hpp): one
// action is one learning step, with the learner's rewards and limits.
#include "rbfnav/learning/navigation_environment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rbfnav/learning/candidate_search.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/parameters.hpp"
#include "rbfnav/world/range_sensor.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {
namespace {

// A 10 x 10 room with a wall from x = 5 to 6, open below y = 2; the target at (8, 5).
MapSpec wall_room() {
  return parse_text_map("name wall\nbounds 0 0 10 10\ntarget 8 5\nrect 5 2 6 10\n", "wall");
}

ExperimentOptions options() {
  ExperimentOptions o = preset_options("default");
  validate(o);
  return o;
}

TEST(NavigationEnvironment, AStepIsOneLearningStepOfTheLearnersLengthWithNoRewardInTheOpen) {
  NavigationEnvironment env(wall_room(), options());
  env.reset_at({2.0, 5.0});
  const EnvironmentStep s = env.step(std::numbers::pi / 2);  // north, in the open
  EXPECT_EQ(s.simulation_steps, 10);  // robot.steps_per_learning_step
  EXPECT_EQ(s.reward, 0.0);
  EXPECT_FALSE(s.terminated || s.truncated);
  EXPECT_NEAR(env.position().x, 2.0, 1e-12);
  EXPECT_NEAR(env.position().y, 6.0, 1e-9);  // R = 10 x 0.1
  EXPECT_EQ(env.stats().learning_steps, 1);
}

TEST(NavigationEnvironment, TheWallAheadFiresTheReflexAndCostsRn) {
  NavigationEnvironment env(wall_room(), options());
  env.reset_at({4.0, 5.0});
  const EnvironmentStep s = env.step(0.0);  // east, into the wall at x = 5
  EXPECT_GE(s.reflexes, 1);
  EXPECT_EQ(s.reward, -0.1);  // learner.reward_obstacle
  // After the reflex the step runs to the end of the straight run: past 10 steps.
  EXPECT_GT(s.simulation_steps, 10);
  EXPECT_LT(env.position().x, 5.0);
}

TEST(NavigationEnvironment, ReachingTheTargetTerminatesWithRpAndEndsTheEpisode) {
  NavigationEnvironment env(wall_room(), options());
  env.reset_at({6.5, 5.0});
  EnvironmentStep s = env.step(0.0);
  EXPECT_FALSE(s.terminated);
  s = env.step(0.0);  // 1.5 to go, the target disc at 0.3: within the second step
  EXPECT_TRUE(s.terminated);
  EXPECT_EQ(s.reward, 2.5);  // learner.reward_target
  EXPECT_LT(s.simulation_steps, 10);
  EXPECT_TRUE(env.done());
  EXPECT_THROW(env.step(0.0), std::logic_error);
}

TEST(NavigationEnvironment, AnEpisodeIsCutOffAtTheEpochsSimulationStepLimit) {
  ExperimentOptions o = options();
  set_parameter(o, "learner.max_epoch_length", "0.1");  // 0.1 diagonals of 14.1: 14 steps of 0.1
  validate(o);
  NavigationEnvironment env(wall_room(), o);
  EXPECT_EQ(env.max_simulation_steps(), 14);
  env.reset_at({2.0, 5.0});
  EXPECT_FALSE(env.step(std::numbers::pi / 2).truncated);
  const EnvironmentStep s = env.step(std::numbers::pi / 2);
  EXPECT_TRUE(s.truncated);
  EXPECT_EQ(s.simulation_steps, 4);
  EXPECT_TRUE(env.done());
}

TEST(NavigationEnvironment, OneSeedGivesOneStartAndOneEpisode) {
  NavigationEnvironment a(wall_room(), options()), b(wall_room(), options());
  a.seed(5);
  b.seed(5);
  a.reset();
  b.reset();
  EXPECT_EQ(a.position().x, b.position().x);
  EXPECT_EQ(a.position().y, b.position().y);
  for (int k = 0; k < 30 && !a.done(); ++k) {
    const EnvironmentStep sa = a.step(a.candidate_heading(k % a.candidates()));
    const EnvironmentStep sb = b.step(b.candidate_heading(k % b.candidates()));
    EXPECT_EQ(sa.reward, sb.reward);
    EXPECT_EQ(a.position().x, b.position().x);
  }
  b.seed(6);
  b.reset();
  a.seed(5);
  a.reset();
  EXPECT_NE(a.position().x, b.position().x);
}

TEST(NavigationEnvironment, TheScanReportsTheWallAndNothingBehindIt) {
  NavigationEnvironment env(wall_room(), options());
  env.reset_at({3.0, 5.0});
  std::vector<double> r(static_cast<std::size_t>(env.beams()));
  env.scan(r);
  EXPECT_NEAR(r[0], 2.0, 1e-6);  // beam 0 east: the wall's face at x = 5
  EXPECT_NEAR(r[static_cast<std::size_t>(env.beams() / 2)], 3.0, 1e-6);  // west: the bound at x = 0
  EXPECT_THROW(env.reset_at({5.5, 5.0}), std::invalid_argument);  // inside the wall
}

// The environment drives as the learner's episode does (its loop between
// two learning steps is written again in navigation_environment.cpp): given
// the headings a greedy rollout chooses, from the same start with the same
// seed, it retraces the rollout (run_episode, learn = false, no escapes)
// step for step, reflexes and all, to the same end (measured: the target
// reached from each start, after 505, 1,071 and 99 steps with 24, 53 and 2
// reflexes). With the environment's straight run after a reflex not ending
// its step, it fails.
TEST(NavigationEnvironment, GreedyHeadingsRetraceTheLearnersRollout) {
  ExperimentOptions o = preset_options("model-free");
  o.learner.escape_steps = 0;          // (the environment has no escapes)
  o.learner.target_candidate = false;  // (the caller would add the target as a candidate)
  o.learner.reachable_candidates = false;  // so that it runs into the wall
  o.learner.reflex_free_candidates = false;
  validate(o);
  const MapSpec map = wall_room();
  NavigationEnvironment env(map, o);
  const ExperimentOptions& run = env.options();  // the map's form of the options
  const PrbfNetwork net = make_initial_network(make_network_structure(map, run), map, run);
  for (const Vec2 start : {Vec2{2.0, 5.0}, Vec2{1.0, 9.0}, Vec2{3.0, 1.0}}) {
    PrbfNetwork copy = net;
    Rng rng(7);
    const EpisodeStats rollout = run_episode(copy, map, run, start, /*learn=*/false,
                                             {env.max_simulation_steps(), std::numeric_limits<double>::infinity()},
                                             rng, nullptr);
    env.seed(7);
    env.reset_at(start);
    const RangeSensor sensor(map.world, run.sensor);
    const CandidateSearch search(run.learner.candidates, run.search_radius(), run.learner.reachable_candidates,
                                 run.search, run.candidate_reach());
    EvalWorkspace ws;
    while (!env.done()) {
      const CandidateChoice c = search.choose(net, sensor, env.position(), ws);
      env.step(c.found ? c.heading : env.heading());
    }
    const EpisodeStats& stepped = env.stats();
    EXPECT_EQ(stepped.reached, rollout.reached) << start.x << ", " << start.y;
    EXPECT_EQ(stepped.simulation_steps, rollout.simulation_steps);
    EXPECT_EQ(stepped.reflexes, rollout.reflexes);
    EXPECT_EQ(stepped.path_length, rollout.path_length);  // the same moves: bit for bit
    EXPECT_GT(rollout.reflexes, 0);  // the wall was in the way
  }
}

}  // namespace
}  // namespace rbfnav
