// Dyna-style planning sweeps: value iteration over remembered positions
// carries the target's value around walls that the optimistic initial
// values point through.
#include <gtest/gtest.h>

#include <string>

#include "rbfnav/learning/dyna_planner.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/world/text_map.hpp"
#include "planning_helpers.hpp"

namespace rbfnav {
namespace {

// Every free point of a 0.5 grid over the map: what a robot that had been
// everywhere would remember.
std::vector<Vec2> free_points(const MapSpec& map) {
  std::vector<Vec2> pts;
  const Box b = map.world->bounds();
  for (double y = b.lo.y + 0.25; y < b.hi.y; y += 0.5)
    for (double x = b.lo.x + 0.25; x < b.hi.x; x += 0.5)
      if (!map.world->blocked({x, y})) pts.push_back({x, y});
  return pts;
}

TEST(DynaPlanner, SweepsLeadTheGreedyRobotOutOfAThickWalledCup) {
  // A cup whose closed end faces the target, walls 3 thick (thick enough for
  // the network to tell the two sides apart; env3's are 1 thick). The
  // initial values, highest toward the target, hold the greedy robot in the
  // closed end; value iteration over the whole free space must learn the
  // way out and around.
  const MapSpec map = parse_text_map(
      "name thick_cup\nbounds 0 0 30 20\ntarget 26 10\npolygon 8 4 20 4 20 16 8 16 8 13 17 13 17 7 8 7\n",
      "thick_cup");
  ExperimentOptions o = preset_options("model-free");
  o.network.lattice_spacing = 1.0;  // one neuron per unit, sigma 0.5 / 1
  o.network.sigma_negative = 0.5;
  o.learner.planning_sweeps = 10;
  o.learner.escape_steps = 0;  // no stuck detector: only the values can get it out
  validate(o);
  PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
  const Vec2 inside{12.0, 10.0};
  auto rollout = [&] { return testing::greedy_rollout(net, map, o, inside); };
  EXPECT_FALSE(rollout().reached);
  const RangeSensor sensor(map.world, o.sensor);
  DynaPlanner planner(sensor, map.target, DynaOptions::from(o));
  planner.remember(free_points(map), net);
  EXPECT_GT(planner.memory().size(), 300u);
  EvalWorkspace ws;
  const double closed_end_before = net.value({16.0, 10.0}, ws);
  std::size_t backups = 0;
  for (int k = 0; k < 10; ++k) backups += planner.sweep(net);
  EXPECT_GE(backups, 99 * planner.memory().size());  // (nearly) every position, every sweep
  const EpisodeStats s = rollout();
  EXPECT_TRUE(s.reached);
  // Out through the open end (x = 8) and around the cup: the shortest way,
  // by the corners (8, 13), (8, 16), (20, 16), is 28.5 long; the straight
  // line 14. Within 30% of the shortest.
  EXPECT_GT(s.path_length, 28.0);
  EXPECT_LT(s.path_length, 1.3 * 28.5);
  // The closed end's value fell toward the truth (about 250 * 0.99^30 = 185)
  // and nothing rose more than 1% above the target's r_p / (1 - gamma) = 250
  // (without the clamp, max backups drift upward).
  EXPECT_LT(net.value({16.0, 10.0}, ws), closed_end_before - 20.0);
  for (const Vec2& p : planner.memory()) EXPECT_LE(net.value(p, ws), 252.5);
}

TEST(DynaPlanner, RemembersOnePositionPerNeuronCellAndRestoresIt) {
  const MapSpec map = testing::shipped_map("env1");
  ExperimentOptions o = preset_options("model-free");
  o.learner.planning_sweeps = 1;
  validate(o);
  const PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
  const RangeSensor sensor(map.world, o.sensor);
  DynaPlanner a(sensor, map.target, DynaOptions::from(o));
  a.remember({{1.1, 1.1}, {1.2, 1.05}, {3.0, 3.0}, {1.15, 1.12}}, net);  // three in one cell
  ASSERT_EQ(a.memory().size(), 2u);
  EXPECT_EQ(a.memory()[0].x, 1.1);
  DynaPlanner b(sensor, map.target, DynaOptions::from(o));
  b.restore(a.memory(), net);
  b.remember({{3.1, 2.9}, {5.0, 5.0}}, net);
  EXPECT_EQ(b.memory().size(), 3u);
}

}  // namespace
}  // namespace rbfnav
