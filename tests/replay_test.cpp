// Replay of the robot's own transitions (replay_memory.hpp,
// prioritized_replay.hpp): the memory's bound and index, its checkpoint,
// and what a replay phase does to V.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/parameters.hpp"
#include "rbfnav/learning/prioritized_replay.hpp"
#include "rbfnav/learning/replay_memory.hpp"
#include "rbfnav/scoring/evaluation.hpp"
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

TEST(ReplayMemory, RaisesTheTransitionsArrivingNearAPoint) {
  ReplayMemory m(kLattice, 8);
  m.add({{12.0, 5.0}, {11.0, 5.0}, 0.0, false});  // arrives at (11, 5)
  m.add({{1.0, 1.0}, {2.0, 1.0}, 0.0, false});    // arrives at (2, 1)
  m.add({{9.0, 5.0}, {10.0, 5.0}, 0.0, false});   // arrives at (10, 5)
  m.add({{10.0, 7.0}, {10.0, 8.0}, 0.0, false});  // arrives at (10, 8): outside the disc's cells
  m.add({{9.0, 4.0}, {10.0, 4.0}, -0.1, false});  // arrives at (10, 4)
  m.index_arrivals();
  ASSERT_EQ(m.size(), 5u);
  // The entries are now ordered by the cell of x_t, tiles of 8 x 8 cells
  // row by row and row-major within one: (2, 1) in tile 0; (10, 4),
  // (10, 5), (11, 5) in tile 1; (10, 8) in tile 4. Contents kept.
  std::vector<Vec2> to;
  for (const Transition& t : m.transitions()) to.push_back(t.to);
  EXPECT_EQ(to, (std::vector<Vec2>{{2.0, 1.0}, {10.0, 4.0}, {10.0, 5.0}, {11.0, 5.0}, {10.0, 8.0}}));
  // Raising: every arrival within the radius below the value, but the one
  // skipped; in entry order.
  std::vector<Vec2> found;
  const auto raise = [&](Vec2 p, double radius, float value, std::uint32_t skip) {
    found.clear();
    return m.raise_arrivals(p, radius, value, skip, [&](std::uint32_t i) {
      EXPECT_EQ(m.priorities()[i], value);
      found.push_back(m.transitions()[i].to);
    });
  };
  for (float& p : m.priorities()) p = 0.0f;
  EXPECT_EQ(raise({10.4, 5.2}, 1.0, 0.5f, 99), 2u);  // (10, 4) is 1.27 away
  EXPECT_EQ(found, (std::vector<Vec2>{{10.0, 5.0}, {11.0, 5.0}}));
  EXPECT_EQ(raise({10.4, 5.2}, 1.3, 0.5f, 99), 3u);  // the two at 0.5 already
  EXPECT_EQ(found, (std::vector<Vec2>{{10.0, 4.0}}));
  EXPECT_EQ(raise({10.4, 5.2}, 1.3, 0.75f, 2), 3u);  // entry 2, (10, 5), skipped
  EXPECT_EQ(found, (std::vector<Vec2>{{10.0, 4.0}, {11.0, 5.0}}));
  EXPECT_EQ(m.priorities()[2], 0.5f);
  EXPECT_EQ(raise({2.0, 1.0}, 0.4, 1.0f, 99), 1u);
  EXPECT_EQ(found, (std::vector<Vec2>{{2.0, 1.0}}));
  EXPECT_EQ(raise({6.0, 6.0}, 1.5, 1.0f, 99), 0u);  // none so near
  EXPECT_EQ(raise({20.0, 10.0}, 50.0, 2.0f, 99), 5u);  // all, from a corner
  EXPECT_EQ(found.size(), 5u);
  // The cell-and-direction slots follow the new order: a move that repeats
  // one replaces that entry.
  m.add({{9.1, 4.1}, {10.1, 4.1}, -0.2, false});
  ASSERT_EQ(m.size(), 5u);
  EXPECT_EQ(m.transitions()[1].reward, -0.2);
  EXPECT_EQ(m.priorities()[1], ReplayMemory::kNew);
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

// Prioritized replay in the corridor, in batches of `batch`: the model-free
// preset, V = 0 everywhere (nothing learned), an empty memory.
struct CorridorReplay {
  explicit CorridorReplay(int batch) : o(preset_options("model-free")) {
    o.learner.replay_budget = 1.0;
    o.learner.replay_batch = batch;
    validate(o);
    structure = make_network_structure(map, o);
    net = std::make_unique<PrbfNetwork>(structure, std::vector<double>(structure->layout().size(), 0.0));
    memory = std::make_unique<ReplayMemory>(structure->layout().lattice(), o.learner.replay_directions);
  }
  // The moves east from x = k to k + 1 for k in [first, last), and the last
  // one into the target if `into_target`.
  void drive(int first, int last, bool into_target) {
    for (int k = first; k < last; ++k) memory->add({{k + 0.0, 5.0}, {k + 1.0, 5.0}, 0.0, false});
    if (into_target) memory->add({{17.0, 5.0}, {17.9, 5.0}, o.learner.reward_target, true});
  }
  MapSpec map = corridor();
  ExperimentOptions o;
  std::shared_ptr<const NetworkStructure> structure;
  std::unique_ptr<PrbfNetwork> net;
  std::unique_ptr<ReplayMemory> memory;
};

// One backup at a time and in batches (learner.replay_batch: the corridor's
// 16 transitions in one group, their targets held while the group is
// backed up): both carry the value back, to within 5% at every point
// (measured, 20000 transitions evaluated: V(3) 12.64 one at a time, 12.32
// in batches of 64; V(16) 14.53 and 14.21).
TEST(PrioritizedReplay, CarriesTheTargetsValueBackAlongTheDrivenWay) {
  std::vector<double> sequential;
  for (const int batch : {1, 64}) {
    SCOPED_TRACE("batch " + std::to_string(batch));
    CorridorReplay c(batch);
    c.drive(2, 17, true);
    const ExperimentOptions& o = c.o;
    const MapSpec& map = c.map;
    PrbfNetwork& net = *c.net;
    ReplayMemory& memory = *c.memory;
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
    std::vector<double> values;
    for (double x = 3.0; x <= 17.0; x += 1.0) values.push_back(v(x));
    if (batch == 1) {
      sequential = values;
    } else {
      for (std::size_t k = 0; k < values.size(); ++k)
        EXPECT_NEAR(values[k], sequential[k], 0.05 * sequential[k]) << "x = " << 3 + k;
    }
    std::printf("batch %d: %zu evaluated, %zu backups, V(3) %.4f V(10) %.4f V(16) %.4f\n", batch, s.evaluated,
                s.backups, v(3.0), v(10.0), v(16.0));
  }
}

// learner.replay_target: the corridor driven east into the target, and
// from every cell also a move back west (the wandering of early epochs).
// Own targets replay the mix of both ways, a random walk's value that the
// westward moves drag down; best targets take each cell's better move, the
// eastward one, and give V as if only the way to the target had been
// driven, or more: in a batch both moves of a cell may back V(x) up toward
// the same best target, one after the other (measured, 20000 transitions
// evaluated, V(3): one at a time 12.64 east only, 12.50 best targets, 0.16
// own targets; in batches of 64 12.32, 15.70, 2.83). The values are still
// rising there (V starts at 0; the straight path's value from x = 3 is
// 215): the figures compare how far each rule got.
TEST(PrioritizedReplay, BestTargetsValueEachCellByItsBestRememberedMove) {
  for (const int batch : {1, 64}) {
    SCOPED_TRACE("batch " + std::to_string(batch));
    const auto v3 = [batch](bool back_and_forth, ReplayTarget rule) {
      CorridorReplay c(batch);
      c.o.learner.replay_target = rule;
      c.drive(2, 17, true);
      if (back_and_forth)
        for (int k = 3; k <= 17; ++k) c.memory->add({{k + 0.0, 5.0}, {k - 1.0, 5.0}, 0.0, false});
      PrioritizedReplay replay(ReplayOptions::from(c.o, c.map.target));
      replay.run(*c.net, *c.memory, 20000);
      EvalWorkspace ws;
      return c.net->value({3.0, 5.0}, ws);
    };
    const double east = v3(false, ReplayTarget::Own);
    const double own = v3(true, ReplayTarget::Own), best = v3(true, ReplayTarget::Best);
    std::printf("batch %d, V(3): east only %.4f; both ways, own targets %.4f, best targets %.4f\n", batch, east, own,
                best);
    EXPECT_GT(east, 0.5);
    EXPECT_GT(best, 0.95 * east);
    EXPECT_LE(best, 2.5 / (1 - 0.99) * std::pow(0.99, 15.0));  // the straight path's value from x = 3
    EXPECT_LT(own, 0.5 * east);
    EXPECT_EQ(v3(false, ReplayTarget::Best), east);  // one move per cell: the same backups
  }
}

// A phase after new moves: the memory renumbers its entries (by the cell of
// x') before the phase queues them, so every new transition is evaluated,
// one at a time and in batches. (Queued before the renumbering, the
// transitions added in cells before the old ones were never evaluated:
// their heap entries named other transitions.)
TEST(PrioritizedReplay, EvaluatesTheTransitionsAddedSinceTheLastPhase) {
  for (const int batch : {1, 64}) {
    SCOPED_TRACE("batch " + std::to_string(batch));
    CorridorReplay c(batch);
    c.drive(10, 17, true);
    ReplayMemory& memory = *c.memory;
    PrioritizedReplay replay(ReplayOptions::from(c.o, c.map.target));
    replay.run(*c.net, memory, 1000);
    for (const float p : memory.priorities()) ASSERT_NE(p, ReplayMemory::kNew);
    c.drive(2, 10, false);  // cells before
    ASSERT_EQ(memory.size(), 16u);
    const ReplayStats s = replay.run(*c.net, memory, memory.size());
    EXPECT_EQ(s.evaluated, memory.size());
    std::size_t unevaluated = 0;
    for (const float p : memory.priorities()) unevaluated += p == ReplayMemory::kNew;
    EXPECT_EQ(unevaluated, 0u);
  }
}

// learner.replay_order uniform: the same corridor, transitions drawn at
// random instead of by priority, also carry the value back (the baseline of
// the comparison); the draws come from the given stream, so the same seed
// gives the same values, and the priorities stay as they were.
TEST(UniformReplay, CarriesTheTargetsValueBackFromRandomDraws) {
  const MapSpec map = corridor();
  ExperimentOptions o = preset_options("model-free");
  o.learner.replay_budget = 1.0;
  o.learner.replay_order = ReplayOrder::Uniform;
  validate(o);
  auto structure = make_network_structure(map, o);
  ReplayMemory memory(structure->layout().lattice(), o.learner.replay_directions);
  for (int k = 2; k < 17; ++k) memory.add({{k + 0.0, 5.0}, {k + 1.0, 5.0}, 0.0, false});
  memory.add({{17.0, 5.0}, {17.9, 5.0}, o.learner.reward_target, true});
  const auto replayed = [&](std::uint64_t seed, std::size_t budget, ReplayStats* stats) {
    PrbfNetwork net(structure, std::vector<double>(structure->layout().size(), 0.0));
    PrioritizedReplay replay(ReplayOptions::from(o, map.target));
    Rng rng(seed);
    *stats = replay.run_uniform(net, memory, budget, rng);
    return net;
  };
  ReplayStats s;
  const PrbfNetwork none = replayed(3, 0, &s);
  EXPECT_EQ(s.evaluated, 0u);
  EvalWorkspace ws;
  EXPECT_EQ(none.value({3.0, 5.0}, ws), 0.0);
  const PrbfNetwork net = replayed(3, 20000, &s);
  EXPECT_EQ(s.evaluated, 20000u);
  EXPECT_GT(s.backups, 1000u);
  double before = 0.0;
  for (double x = 3.0; x <= 16.0; x += 1.0) {
    EXPECT_GT(net.value({x, 5.0}, ws), before) << "x = " << x;
    before = net.value({x, 5.0}, ws);
  }
  EXPECT_GT(net.value({3.0, 5.0}, ws), 0.5);
  for (const float p : memory.priorities()) EXPECT_EQ(p, ReplayMemory::kNew);
  ReplayStats again;
  const PrbfNetwork same = replayed(3, 20000, &again);
  EXPECT_TRUE(std::equal(net.ys().begin(), net.ys().end(), same.ys().begin()));
  const PrbfNetwork other = replayed(4, 20000, &again);
  EXPECT_FALSE(std::equal(net.ys().begin(), net.ys().end(), other.ys().begin()));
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

// A run with replay stopped after epoch 8 and resumed writes what the
// whole run writes, with either order (uniform draws from the run's random
// stream, which the checkpoint keeps); replay.csv has one row per epoch,
// each phase within its budget (5 x the epoch's learning steps).
TEST(PrioritizedReplay, AStoppedRunResumesToTheSameOutputs) {
  namespace fs = std::filesystem;
  const MapSpec map = load_map(std::string(RBFNAV_TEST_MAPS_DIR) + "/env1.map");
  for (const auto& [order, batch] : {std::pair{ReplayOrder::Prioritized, 1}, std::pair{ReplayOrder::Prioritized, 64},
                                      std::pair{ReplayOrder::Uniform, 1}}) {
    SCOPED_TRACE(order == ReplayOrder::Uniform ? "uniform" : "prioritized, batch " + std::to_string(batch));
    ExperimentOptions o = preset_options("model-free");
    o.epochs = 16;
    o.seed = 5;
    o.learner.replay_budget = 5.0;
    o.learner.replay_order = order;
    o.learner.replay_batch = batch;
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
    for (const char* f : {"metrics.csv", "trajectories.csv", "value_after.csv", "model.bin", "replay.csv"})
      EXPECT_EQ(slurp(base / "whole" / f), slurp(base / "stopped" / f)) << f;
    std::istringstream replay(slurp(base / "whole" / "replay.csv")), metrics(slurp(base / "whole" / "metrics.csv"));
    std::string line, mline;
    std::getline(replay, line);
    EXPECT_EQ(line, kReplayCsvHeader);
    std::getline(metrics, mline);
    int rows = 0;
    std::size_t backups = 0;
    while (std::getline(replay, line) && std::getline(metrics, mline)) {
      std::size_t epoch, transitions, evaluated, backed;
      char c;
      std::istringstream(line) >> epoch >> c >> transitions >> c >> evaluated >> c >> backed;
      EXPECT_EQ(epoch, static_cast<std::size_t>(rows));
      const std::size_t steps = std::stoul(mline.substr(mline.find(',') + 1));
      EXPECT_LE(evaluated, 5 * steps);
      if (order == ReplayOrder::Uniform) {
        EXPECT_EQ(evaluated, 5 * steps);  // no early stop
      }
      EXPECT_LE(backed, evaluated);
      EXPECT_GT(transitions, 0u);
      backups += backed;
      ++rows;
    }
    EXPECT_EQ(rows, 16);
    EXPECT_GT(backups, 0u);
    fs::remove_all(base);
  }
}

}  // namespace
}  // namespace rbfnav

namespace rbfnav {
namespace {

// The model-free preset with prioritized replay (`budget` transitions per
// learning step, 0: none; targets by `rule`) on env3, after `epochs`
// epochs: the greedy success rate of the seed's network, and its V at the
// target.
struct Env3Run {
  double success;
  double v_target;
};
Env3Run model_free_env3(std::uint64_t seed, int epochs, double budget, ReplayTarget rule) {
  const MapSpec map = load_map(std::string(RBFNAV_TEST_MAPS_DIR) + "/env3.map");
  ExperimentOptions o = preset_options("model-free");
  o.seed = seed;
  o.epochs = epochs;
  o.learner.replay_budget = budget;
  o.learner.replay_target = rule;
  validate(o);
  Learner learner(map, make_network_structure(map, o), o);
  for (int e = 0; e < epochs; ++e) learner.run_epoch();
  EvalWorkspace ws;
  return {evaluate(learner.network(), map, o, 1000).success_rate, learner.network().value(map.target, ws)};
}

// learner.replay_interval N: a phase every N learning steps of the epoch
// and one after it (learning steps / N + 1 in all), together evaluating at
// most the budget of the epoch's learning steps, as the one phase after it
// does with N = 0; the phases during the epoch change what the robot then
// does. Measured (env3, seed 1, budget 2, N = 5): a first epoch of 91
// learning steps, 19 phases, 182 transitions evaluated (each phase its
// whole budget); with N = 0, 53 steps, one phase, 106.
TEST(PrioritizedReplay, AnIntervalReplaysDuringTheEpochWithinItsBudget) {
  const MapSpec map = load_map(std::string(RBFNAV_TEST_MAPS_DIR) + "/env3.map");
  const auto first_epoch = [&](int interval, EpisodeStats* s) {
    ExperimentOptions o = preset_options("model-free");
    o.seed = 1;
    o.learner.replay_budget = 2.0;
    o.learner.replay_interval = interval;
    validate(o);
    Learner learner(map, make_network_structure(map, o), o);
    *s = learner.run_epoch();
    std::printf("interval %d: %ld learning steps, %zu phases, %zu evaluated, %zu backups\n", interval,
                s->learning_steps, learner.last_replay().phases, learner.last_replay().evaluated,
                learner.last_replay().backups);
    return std::make_pair(learner.last_replay(), learner.network());
  };
  EpisodeStats after, during;
  const auto [one, net_after] = first_epoch(0, &after);
  const auto [many, net_during] = first_epoch(5, &during);
  EXPECT_EQ(one.phases, 1u);
  EXPECT_EQ(many.phases, static_cast<std::size_t>(during.learning_steps / 5 + 1));
  ASSERT_GE(many.phases, 5u);  // a long first epoch: many phases
  EXPECT_LE(many.evaluated, static_cast<std::size_t>(2 * during.learning_steps));
  EXPECT_GT(many.evaluated, static_cast<std::size_t>(during.learning_steps));  // the phases did evaluate
  EXPECT_NE(during.learning_steps, after.learning_steps);  // the robot drove otherwise
  EXPECT_FALSE(std::equal(net_after.ys().begin(), net_after.ys().end(), net_during.ys().begin()));
}

// Replay speeds learning up: after 10 epochs on env3 the model-free preset
// with prioritized replay reaches the target from more starts than the same
// runs without it (the control: budget 0). Measured: 0.77, 0.91, 0.87,
// 0.98, 0.74 with replay against 0.71, 0.74, 0.71, 0.71, 0.70 (means 0.854
// and 0.714).
TEST(PrioritizedReplay, SpeedsUpModelFreeLearningOnEnv3) {
  double with = 0.0, without = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const double a = model_free_env3(seed, 10, 2.0, ReplayTarget::Own).success;
    const double b = model_free_env3(seed, 10, 0.0, ReplayTarget::Own).success;
    std::printf("env3, 10 epochs, seed %llu: success %.2f with replay, %.2f without\n",
                static_cast<unsigned long long>(seed), a, b);
    with += a / 5;
    without += b / 5;
  }
  EXPECT_GT(with, without + 0.08);
}

// Over 200 epochs own targets erode V (they value the mix of every
// remembered move: prioritized_replay.hpp) and the policy fails; best
// targets hold it. Measured, seeds 1-3: best targets 1.00, 0.97, 0.97
// (V at the target 249.1, 243.6, 225.6), own targets 0.02, 0.50, 0.08
// (216.7, 247.5, 22.6). With best targets off (own in both runs) the test
// fails.
TEST(PrioritizedReplay, BestTargetsHoldEnv3WhereOwnTargetsErodeIt) {
  double own = 0.0, best = 0.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Env3Run a = model_free_env3(seed, 200, 2.0, ReplayTarget::Best);
    const Env3Run b = model_free_env3(seed, 200, 2.0, ReplayTarget::Own);
    std::printf("env3, 200 epochs, seed %llu: best targets success %.2f V(target) %.1f; own %.2f, %.1f\n",
                static_cast<unsigned long long>(seed), a.success, a.v_target, b.success, b.v_target);
    EXPECT_GE(a.success, 0.9) << "seed " << seed;
    best += a.success / 3;
    own += b.success / 3;
  }
  EXPECT_LT(own, best - 0.3);
}

}  // namespace
}  // namespace rbfnav
