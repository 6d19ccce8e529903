// Planning on the map the range sensor builds: the exact Bellman values on
// the lattice of cells known free, walls at the lowest value beside them,
// cells behind walls unknown, the frontier's optimism, and a greedy robot led
// out of env3's thin-walled cup by them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "rbfnav/learning/learner.hpp"
#include "rbfnav/world/range_sensor.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/learning/sensed_graph_planner.hpp"
#include "rbfnav/world/shortest_path.hpp"
#include "rbfnav/world/text_map.hpp"
#include "planning_helpers.hpp"

namespace rbfnav {
namespace {

ExperimentOptions planning_options() {
  ExperimentOptions o = preset_options("mapping");
  o.sensor.range = 4.0;
  o.network.lattice_spacing = 1.0;
  validate(o);
  return o;
}

std::size_t slot(const NeuronLayout& layout, Vec2 p) {
  const Lattice& l = layout.lattice();
  return static_cast<std::size_t>(std::lround((p.y - l.origin.y) / l.spacing)) * l.nx +
         static_cast<std::size_t>(std::lround((p.x - l.origin.x) / l.spacing));
}

TEST(SensedGraphPlanner, SolvesTheBellmanEquationOnTheOpenLattice) {
  // No obstacle within the robot's sight: every value is the target's offer
  // V_T = r_p / (1 - gamma), discounted by gamma^(length / R) along the
  // shortest 8-neighbour lattice path to a node within R + target radius of
  // the target, and from there by the straight step to the target's disk
  // (its distance less the target radius). With spacing 1 and R = 1 the
  // octile lengths are exact.
  const MapSpec map = parse_text_map("name open\nbounds 0 0 30 30\ntarget 15 15\n", "open");
  const ExperimentOptions o = planning_options();
  ASSERT_DOUBLE_EQ(o.search_radius(), 1.0);
  ASSERT_DOUBLE_EQ(o.robot.target_radius, 0.3);
  PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
  const RangeSensor sensor(map.world, o.sensor);
  SensedGraphPlanner planner(sensor, map.target, net.shared_structure(), GraphPlannerOptions::from(o));
  planner.sense({{15.0, 15.0}});  // the rays reach every cell within 4
  const std::size_t seen = planner.nodes();
  EXPECT_GE(seen, 49u);  // the lattice points within 4 of (15, 15), and cells the rays end in
  EXPECT_LE(seen, 69u);  // (within 4.5)
  EXPECT_EQ(planner.walls(), 0u);
  EXPECT_EQ(planner.rays(), static_cast<std::size_t>(o.sensor.beams));
  // A step into the target is worth r_p + gamma V_T = V_T = r_p / (1 - gamma),
  // the fixed point of the bootstrap there, which the target's neuron gets.
  const double offer = o.learner.reward_target / (1.0 - o.learner.gamma);
  EXPECT_EQ(planner.plan(net), seen);
  EXPECT_DOUBLE_EQ(net.y(net.structure().layout().target_index()), offer);
  const double g = o.learner.gamma;
  const NeuronLayout& layout = net.structure().layout();
  // (15, 15): the target's own cell, in its disk: the offer itself.
  EXPECT_NEAR(net.y(slot(layout, {15, 15})), offer, 1e-9);
  // (16, 15): within R + 0.3 of the target, in sight: a step of 1 - 0.3.
  EXPECT_NEAR(net.y(slot(layout, {16, 15})), std::pow(g, 0.7) * offer, 1e-9);
  // (16, 16): sqrt 2 > 1.3 away, not in sight: a diagonal step to the
  // target's cell (sqrt 2 < 1 + 0.7 through (16, 15)).
  EXPECT_NEAR(net.y(slot(layout, {16, 16})), std::pow(g, std::sqrt(2.0)) * offer, 1e-9);
  // (17, 15): one step of 1 to (16, 15).
  EXPECT_NEAR(net.y(slot(layout, {17, 15})), std::pow(g, 1.7) * offer, 1e-9);
  // (18, 17): two diagonal steps to (16, 15), then its step of 0.7 (the
  // target's cell is 2 sqrt 2 + 1 away).
  EXPECT_NEAR(net.y(slot(layout, {18, 17})), std::pow(g, 2.0 * std::sqrt(2.0) + 0.7) * offer, 1e-9);
  // The frontier: (19, 15) is a node whose neighbour (20, 15) is unseen, so
  // the optimistic initial value y(20, 15) = V_T gamma^5 offers gamma y;
  // below the target's way (gamma^3.7 offer), so the target's way wins.
  EXPECT_NEAR(net.y(slot(layout, {19, 15})), std::pow(g, 3.7) * offer, 1e-9);
}

TEST(SensedGraphPlanner, LowersSeenWallsAndLetsTheFrontierPull) {
  // A wall across the middle with one gap; the robot has scanned only from
  // the left. The cells where its rays stopped are walls and take the lowest
  // planned value beside them; the wall's inside and what lies behind it
  // stay unknown (no ray got there), so they keep their values; an unknown
  // cell whose value is raised pulls its known neighbours toward it.
  const MapSpec map = parse_text_map("name wall\nbounds 0 0 30 10\ntarget 28 5\nrect 10 0 11 8\n", "wall");
  const ExperimentOptions o = planning_options();
  PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
  const NeuronLayout& layout = net.structure().layout();
  const RangeSensor sensor(map.world, o.sensor);
  SensedGraphPlanner planner(sensor, map.target, net.shared_structure(), GraphPlannerOptions::from(o));
  planner.sense({{8.0, 5.0}});
  EXPECT_GT(planner.walls(), 5u);
  EXPECT_EQ(planner.cell(slot(layout, {10, 5})), SensedGraphPlanner::Cell::Wall);  // its face, where rays stop
  EXPECT_EQ(planner.cell(slot(layout, {11, 5})), SensedGraphPlanner::Cell::Unknown);  // behind the face
  EXPECT_EQ(planner.cell(slot(layout, {11, 3})), SensedGraphPlanner::Cell::Unknown);
  EXPECT_EQ(planner.cell(slot(layout, {12, 3})), SensedGraphPlanner::Cell::Unknown);
  EXPECT_EQ(planner.cell(slot(layout, {9, 5})), SensedGraphPlanner::Cell::Free);
  EXPECT_GT(net.y(slot(layout, {10, 5})), 100.0);  // optimistic, inside the wall
  // The layers behind a face: the cutoff, in cells.
  const double h = o.network.lattice_spacing;
  const int layers = static_cast<int>(std::ceil(net.structure().cutoff() / h));
  ASSERT_GE(layers, 2);
  const Vec2 deep{10 + layers * h, 3}, past{10 + (layers + 1) * h, 3};
  const double beyond = net.y(slot(layout, past));
  // A lure: an unknown cell beyond the sensor (x = 3 is 5 from x = 8) raised
  // to 1000; its known neighbour (4, 5) is worth gamma * 1000 + r (no ray
  // stopped near it: r = 0).
  net.set_y(slot(layout, {3, 5}), 1000.0);
  planner.plan(net);
  const double beside = std::min({net.y(slot(layout, {9, 4})), net.y(slot(layout, {9, 5})), net.y(slot(layout, {9, 6}))});
  EXPECT_GT(beside, 900.0);  // the lure's way (about 0.99^6.2 * 1000), not the straight path's 208
  EXPECT_EQ(net.y(slot(layout, {10, 5})), beside);
  // (11, 3): unknown, beside a wall and no free cell: behind the walls, it
  // takes the wall's value, so its optimism does not leak through; so do
  // the layers behind it out to the cutoff (the deepest takes at most the
  // lowest of the layer before it); the cell past them is left as it was.
  EXPECT_GE(planner.behind_walls(), 5u * layers);
  EXPECT_EQ(net.y(slot(layout, {11, 3})),
            std::min({net.y(slot(layout, {10, 2})), net.y(slot(layout, {10, 3})), net.y(slot(layout, {10, 4}))}));
  EXPECT_LT(net.y(slot(layout, {11, 3})), 1000.0);
  const Vec2 before_deep{deep.x - h, 3};
  EXPECT_LE(net.y(slot(layout, deep)),
            std::min({net.y(slot(layout, {before_deep.x, 2})), net.y(slot(layout, {before_deep.x, 3})),
                      net.y(slot(layout, {before_deep.x, 4}))}));
  EXPECT_LT(net.y(slot(layout, deep)), 1000.0);
  EXPECT_EQ(net.y(slot(layout, past)), beyond);
  EXPECT_GT(beyond, 100.0);  // optimistic, untouched
  EXPECT_NEAR(net.y(slot(layout, {4, 5})), o.learner.gamma * 1000.0, 1e-9);
  EXPECT_NEAR(net.y(slot(layout, {8, 5})), std::pow(o.learner.gamma, 5.0) * 1000.0, 1e-9);
  EXPECT_EQ(net.y(slot(layout, {3, 5})), 1000.0);  // unknown: left as it was
}

TEST(SensedGraphPlanner, TheExploitPlanLeadsOnlyWhereAWayIsKnown) {
  // Sensed from the target only (every cell within 4 known), with a lure:
  // the unknown cell (20, 15), beside the known (19, 15), raised to 1000, as
  // an optimistic value the robot never sensed stands in a trained V (the
  // inside of a wall whose face no ray ended on: 32room_000). plan() lets
  // the frontier pull toward it, and a greedy robot that no longer learns
  // stays there; plan_to_exploit() values only the ways through known
  // cells, lowers the cells around them, and the robot reaches the target.
  const MapSpec map = parse_text_map("name open\nbounds 0 0 30 30\ntarget 15 15\n", "open");
  ExperimentOptions o = planning_options();
  o.learner.escape_steps = 0;  // no stuck detector: only the values lead
  validate(o);
  PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
  const NeuronLayout& layout = net.structure().layout();
  const RangeSensor sensor(map.world, o.sensor);
  SensedGraphPlanner planner(sensor, map.target, net.shared_structure(), GraphPlannerOptions::from(o));
  planner.sense({{15.0, 15.0}});
  ASSERT_EQ(planner.cell(slot(layout, {20, 15})), SensedGraphPlanner::Cell::Unknown);
  ASSERT_EQ(planner.cell(slot(layout, {19, 15})), SensedGraphPlanner::Cell::Free);
  const double far_before = net.y(slot(layout, {27, 27}));
  net.set_y(slot(layout, {20, 15}), 1000.0);
  const Vec2 start{18.6, 15.2};
  const double g = o.learner.gamma, offer = o.learner.reward_target / (1.0 - g);
  PrbfNetwork explore = net;
  planner.plan(explore);
  EXPECT_GT(explore.y(slot(layout, {19, 15})), 900.0);  // gamma * 1000: the lure's pull
  EXPECT_FALSE(testing::greedy_rollout(explore, map, o, start).reached);
  EXPECT_GT(planner.plan_to_exploit(net), 40u);
  // The known ways' Bellman values (as on the open lattice), the lure's
  // left out; the lure itself at the lowest value beside it.
  EXPECT_NEAR(net.y(slot(layout, {19, 15})), std::pow(g, 3.7) * offer, 1e-9);
  EXPECT_NEAR(net.y(slot(layout, {17, 15})), std::pow(g, 1.7) * offer, 1e-9);
  EXPECT_NEAR(net.y(slot(layout, {18, 17})), std::pow(g, 2.0 * std::sqrt(2.0) + 0.7) * offer, 1e-9);
  const double beside = std::min({net.y(slot(layout, {19, 14})), net.y(slot(layout, {19, 15})),
                                  net.y(slot(layout, {19, 16}))});
  EXPECT_EQ(net.y(slot(layout, {20, 15})), beside);
  // Past the cutoff from every known cell: as it was.
  EXPECT_EQ(net.y(slot(layout, {27, 27})), far_before);
  const EpisodeStats s = testing::greedy_rollout(net, map, o, start);
  EXPECT_TRUE(s.reached);
  EXPECT_LT(s.path_length, 1.2 * (distance(start, map.target) - o.robot.target_radius));
}

TEST(SensedGraphPlanner, LeadsTheGreedyRobotOutOfEnv3sCup) {
  // env3's cup (walls 1 thick) faces the target with its closed end; the
  // optimistic values hold a greedy robot inside. Sensed from a walk
  // through the free space and planned, the values lead it out and around.
  // The walls are as thick as the default lattice's spacing, too thin for
  // sigma 1 to hold the step across them: this runs at spacing 0.5.
  const MapSpec map = testing::shipped_map("env3");
  ExperimentOptions o = planning_options();
  o.network.lattice_spacing = 0.5;
  o.network.sigma_negative = 0.25;
  o.learner.escape_steps = 0;  // no stuck detector: only the values can get it out
  validate(o);
  PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
  const Vec2 inside{12.0, 10.0};
  auto rollout = [&] { return testing::greedy_rollout(net, map, o, inside); };
  EXPECT_FALSE(rollout().reached);
  const RangeSensor sensor(map.world, o.sensor);
  SensedGraphPlanner planner(sensor, map.target, net.shared_structure(), GraphPlannerOptions::from(o));
  std::vector<Vec2> walk;  // every 2 map units over the free space
  for (double y = 1.0; y < 20.0; y += 2.0)
    for (double x = 1.0; x < 20.0; x += 2.0)
      if (!map.world->blocked({x, y})) walk.push_back({x, y});
  planner.sense(walk);
  planner.plan(net);
  const EpisodeStats s = rollout();
  EXPECT_TRUE(s.reached);
  // Out of the open end (x = 8) and around, within 30% of the shortest
  // way (about 17.5; the straight line is 6).
  const double shortest = AnyAngleField::for_map(map).distance(inside);
  EXPECT_GT(shortest, 15.0);
  EXPECT_GT(s.path_length, shortest - o.robot.target_radius - 1e-9);
  EXPECT_LT(s.path_length, 1.3 * shortest);
}

TEST(SensedGraphPlanner, PlansWhenDueAndOtherwiseSetsThePlannedValuesBack) {
  // learner.replan_steps_per_node = 1: a plan once the epochs since the
  // last made as many learning steps as the graph has nodes, and only if
  // the map changed; in between, the epoch's online changes near its path
  // are undone.
  const MapSpec map = parse_text_map("name open\nbounds 0 0 30 30\ntarget 15 15\n", "open");
  ExperimentOptions o = planning_options();
  o.learner.replan_steps_per_node = 1.0;
  validate(o);
  PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
  const std::size_t p = slot(net.structure().layout(), {17, 15});
  const double initial = net.y(p);
  const RangeSensor sensor(map.world, o.sensor);
  SensedGraphPlanner planner(sensor, map.target, net.shared_structure(), GraphPlannerOptions::from(o));
  EXPECT_EQ(planner.sense_and_plan({{15.0, 15.0}}, 10, net), 0u);  // 10 steps < the nodes
  const long n = static_cast<long>(planner.nodes());
  ASSERT_GT(n, 10);
  EXPECT_EQ(net.y(p), initial);
  EXPECT_EQ(planner.clock().steps_since_plan, 10);
  EXPECT_EQ(planner.sense_and_plan({{15.0, 15.0}}, n - 10, net), static_cast<std::size_t>(n));  // due
  const double planned = net.y(p);
  EXPECT_NE(planned, initial);
  EXPECT_EQ(planner.clock().steps_since_plan, 0);
  EXPECT_EQ(planner.clock().changes_at_plan, planner.changes());
  net.set_y(p, -3.0);  // as an online update near the path would
  EXPECT_EQ(planner.sense_and_plan({{15.2, 15.1}}, 1000, net), 0u);  // the same cell: nothing new
  EXPECT_EQ(net.y(p), planned);
  EXPECT_EQ(planner.clock().steps_since_plan, 1000);
}

TEST(SensedGraphPlanner, RestoresFromItsMemoryExactly) {
  const MapSpec map = testing::shipped_map("env2");
  const ExperimentOptions o = planning_options();
  const RangeSensor sensor(map.world, o.sensor);
  PrbfNetwork a = make_initial_network(make_network_structure(map, o), map, o);
  SensedGraphPlanner first(sensor, map.target, a.shared_structure(), GraphPlannerOptions::from(o));
  first.sense({{2.0, 2.0}, {2.1, 2.05}, {7.0, 2.0}, {9.0, 9.0}});  // two in one cell
  EXPECT_EQ(first.memory().size(), 3u);
  first.plan(a);
  first.sense({{18.0, 17.0}});  // mapped after the plan: not in it
  PrbfNetwork b = a;
  SensedGraphPlanner second(sensor, map.target, b.shared_structure(), GraphPlannerOptions::from(o));
  second.sense({{15.0, 15.0}});
  second.restore(first.memory(), first.clock(), first.last_plan());
  EXPECT_EQ(second.nodes(), first.nodes());
  EXPECT_EQ(second.walls(), first.walls());
  EXPECT_EQ(second.changes(), first.changes());
  EXPECT_LT(first.last_plan().size(), first.nodes());
  // An epoch without a plan sets the planned values back near its path
  // (from the restored plan), then the next plan is the same.
  for (PrbfNetwork* net : {&a, &b})
    for (std::size_t p = 0; p < net->size(); p += 7) net->set_y(p, net->y(p) - 0.5);  // online updates
  EXPECT_EQ(first.sense_and_plan({{9.0, 9.0}}, 1, a), 0u);
  EXPECT_EQ(second.sense_and_plan({{9.0, 9.0}}, 1, b), 0u);
  for (std::size_t p = 0; p < a.size(); ++p) ASSERT_EQ(a.y(p), b.y(p)) << p;
  first.plan(a);
  second.plan(b);
  for (std::size_t p = 0; p < a.size(); ++p) ASSERT_EQ(a.y(p), b.y(p)) << p;
  // A plan or clock that does not fit the memory's map is refused.
  std::vector<double> bad(first.nodes() + first.walls() + 1, 1.0);  // more than every node ever
  EXPECT_THROW(second.restore(first.memory(), first.clock(), bad), std::invalid_argument);
  bad = first.last_plan();
  bad[0] = std::nan("");
  EXPECT_THROW(second.restore(first.memory(), first.clock(), bad), std::invalid_argument);
  SensedGraphPlanner::Clock late = first.clock();
  late.walls_at_plan = first.walls() + 1;
  EXPECT_THROW(second.restore(first.memory(), late, first.last_plan()), std::invalid_argument);
}

TEST(SensedGraphPlanner, SettingBackTheMovedNeuronsEqualsScanningTheWindows) {
  // After an epoch the planner sets the planned values back: either over
  // the whole cutoff windows around the epoch's positions, or only for the
  // neurons the TD updates moved (and the walls sensed since the last plan
  // that a window reaches). Learning epochs on twin networks, one each way:
  // the networks must stay equal bit for bit, on a complete and on a pruned
  // layout (the sensing radius reaches past the windows, so walls wait).
  for (const bool prune : {false, true}) {
    const MapSpec map = testing::shipped_map("env1");
    ExperimentOptions o = preset_options("mapping");
    o.network.prune_deep_obstacles = prune;
    o.learner.replan_steps_per_node = 0.03;  // plans now and then
    validate(o);
    PrbfNetwork scanned = make_initial_network(make_network_structure(map, o), map, o);
    PrbfNetwork tracked = scanned;
    ASSERT_EQ(scanned.structure().layout().complete(), !prune);
    const RangeSensor sensor(map.world, o.sensor);
    SensedGraphPlanner scanning(sensor, map.target, scanned.shared_structure(), GraphPlannerOptions::from(o)),
        tracking(sensor, map.target, tracked.shared_structure(), GraphPlannerOptions::from(o));
    MovedNeurons moved;
    moved.reset(tracked.size());
    Rng starts(5), rng_scanned(9), rng_tracked(9);
    const EpisodeLimits limits{400, std::numeric_limits<double>::infinity()};
    std::size_t plans = 0, epochs_without_plan = 0, moved_total = 0;
    for (int epoch = 0; epoch < 40; ++epoch) {
      const Vec2 start = map.world->sample_free(starts, 0.3, map.target, 1.0);
      Trajectory a, b;
      const EpisodeStats sa = run_episode(scanned, map, o, start, true, limits, rng_scanned, &a);
      const EpisodeStats sb = run_episode(tracked, map, o, start, true, limits, rng_tracked, &b, nullptr, &moved);
      ASSERT_EQ(a, b) << "epoch " << epoch;
      moved_total += moved.list().size();
      const std::vector<std::uint32_t> moved_copy = moved.list();
      const std::size_t planned = scanning.sense_and_plan(a, sa.learning_steps, scanned);
      EXPECT_EQ(tracking.sense_and_plan(b, sb.learning_steps, tracked, &moved.list()), planned);
      moved.clear();
      (planned > 0 ? plans : epochs_without_plan) += 1;
      for (std::size_t p = 0; p < scanned.size(); ++p)
        ASSERT_EQ(scanned.y(p), tracked.y(p)) << "prune " << prune << " epoch " << epoch << " neuron " << p << " cell "
                                              << int(scanning.cell(p)) << " moved "
                                              << (std::find(moved_copy.begin(), moved_copy.end(), p) != moved_copy.end());
    }
    std::printf("prune %d: %zu plans, %zu epochs set back without one, %zu neurons moved\n", prune, plans,
                epochs_without_plan, moved_total);
    EXPECT_GT(plans, 5u);
    EXPECT_GT(epochs_without_plan, 5u);  // set back without a plan after them
    EXPECT_GT(moved_total, 40u * 10u);
  }
}

TEST(SensedGraphPlanner, APlanIsAFunctionOfTheMapAndTheNetwork) {
  // Every plan starts from nothing: round by round, with new scans and
  // online changes of the unknown cells' values (the frontier's among them),
  // a planner that has planned before and one rebuilt from its memory
  // alone plan the same bits.
  const MapSpec map = testing::shipped_map("env3");
  const ExperimentOptions o = preset_options("mapping");
  const RangeSensor sensor(map.world, o.sensor);
  PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
  SensedGraphPlanner planner(sensor, map.target, net.shared_structure(), GraphPlannerOptions::from(o));
  Rng rng(11);
  std::size_t rounds_with_values = 0;
  for (int round = 0; round < 8; ++round) {
    std::vector<Vec2> path;
    for (int k = 0; k < 4; ++k) path.push_back(map.world->sample_free(rng, 0.3, map.target, 0.0));
    planner.sense(path);
    const NeuronLayout& layout = net.structure().layout();
    for (int k = 0; k < 400; ++k) {
      const auto s = static_cast<std::size_t>(rng.uniform(0.0, static_cast<double>(layout.lattice_size() - 1)));
      if (planner.cell(s) == SensedGraphPlanner::Cell::Unknown) net.set_y(s, net.y(s) * rng.uniform(0.3, 1.3));
    }
    PrbfNetwork fresh = net;
    SensedGraphPlanner rebuilt(sensor, map.target, fresh.shared_structure(), GraphPlannerOptions::from(o));
    rebuilt.restore(planner.memory(), planner.clock());
    const std::size_t valued = planner.plan(net);
    EXPECT_EQ(rebuilt.plan(fresh), valued) << "round " << round;
    rounds_with_values += valued > 0;
    for (std::size_t p = 0; p < net.size(); ++p) ASSERT_EQ(net.y(p), fresh.y(p)) << "round " << round << " neuron " << p;
  }
  EXPECT_EQ(rounds_with_values, 8u);
}

TEST(SensedGraphPlanner, NeverMapsWhatNoRayReached) {
  // A ring of walls around a free pocket, and the same ring filled with
  // rock: scanned from everywhere outside, the two maps give the same
  // occupancy map, and no cell inside the ring's outer face is free.
  const std::string outside = "name ring\nbounds 0 0 20 20\ntarget 17 10\n";
  const MapSpec pocket = parse_text_map(outside + "rect 4 4 10 5\nrect 4 9 10 10\nrect 4 4 5 10\nrect 9 4 10 10\n", "p");
  const MapSpec rock = parse_text_map(outside + "rect 4 4 10 10\n", "r");
  const ExperimentOptions o = preset_options("mapping");
  std::vector<Vec2> walk;
  for (double y = 0.5; y < 20.0; y += 1.0)
    for (double x = 0.5; x < 20.0; x += 1.0)
      if (!rock.world->blocked({x, y})) walk.push_back({x, y});
  const RangeSensor ps(pocket.world, o.sensor), rs(rock.world, o.sensor);
  const auto structure = make_network_structure(pocket, o);
  const GraphPlannerOptions g = GraphPlannerOptions::from(o);
  SensedGraphPlanner a(ps, pocket.target, structure, g), b(rs, rock.target, structure, g);
  a.sense(walk);
  b.sense(walk);
  ASSERT_EQ(a.nodes(), b.nodes());
  ASSERT_EQ(a.walls(), b.walls());
  const NeuronLayout& layout = structure->layout();
  for (std::size_t s = 0; s < layout.lattice_size(); ++s) {
    ASSERT_EQ(a.cell(s), b.cell(s)) << s;
    const Vec2 c = layout.centre(static_cast<std::uint32_t>(s));
    if (c.x > 4.5 && c.x < 9.5 && c.y > 4.5 && c.y < 9.5) {
      EXPECT_NE(a.cell(s), SensedGraphPlanner::Cell::Free) << s;
    }
  }
  EXPECT_GT(a.walls(), 40u);
  // The control: with the sensor's line of sight off (rays report the map
  // behind the first wall too), the same walk maps the two apart.
  ExperimentOptions see = o;
  see.sensor.line_of_sight = false;
  const RangeSensor pst(pocket.world, see.sensor), rst(rock.world, see.sensor);
  SensedGraphPlanner at(pst, pocket.target, structure, g), bt(rst, rock.target, structure, g);
  at.sense(walk);
  bt.sense(walk);
  std::size_t cells_differ = 0;
  for (std::size_t s = 0; s < layout.lattice_size(); ++s) cells_differ += at.cell(s) != bt.cell(s);
  EXPECT_GT(cells_differ, 0u) << "seeing through walls mapped the pocket as the rock";
}

}  // namespace
}  // namespace rbfnav
