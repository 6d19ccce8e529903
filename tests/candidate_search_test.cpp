// The greedy search's fast paths (one shared gather, the cache, TBB) against
// the per-candidate path: the same chosen direction, except on near-ties
// within the float rounding, which must be rare.
#include <gtest/gtest.h>

#include <cstdio>
#include <tbb/global_control.h>

#include "rbfnav/learning/candidate_search.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/world/text_map.hpp"
#include "rbfnav/world/vector_world.hpp"

namespace rbfnav {
namespace {

MapSpec env(const char* name) {
  return load_text_map(std::string(RBFNAV_TEST_MAPS_DIR) + "/" + name + ".map");
}

// A learned network to search on (values of every shape, both signs).
PrbfNetwork trained(const MapSpec& map, const ExperimentOptions& o, int epochs) {
  Learner l(map, make_network_structure(map, o), o);
  for (int e = 0; e < epochs; ++e) l.run_epoch();
  return l.network();
}

TEST(CandidateSearch, FastPathsChooseAsPerCandidate) {
  for (const char* name : {"env1", "env3"}) {
    const MapSpec map = env(name);
    for (const char* preset : {"default", "paper"}) {
      ExperimentOptions o = preset_options(preset);
      const PrbfNetwork net = trained(map, o, 20);
      SearchOptions per;
      per.shared_gather = false;
      SearchOptions shared;
      shared.cache_margin = 0.0;
      SearchOptions cached;  // shared + cache
      cached.cache_margin = 1.0;
      SearchOptions parallel;  // shared, no cache, threads at every search
      parallel.cache_margin = 0.0;
      parallel.parallel_threshold = 1;
      const CandidateSearch a(o.learner.candidates, o.search_radius(), o.learner.reachable_candidates, per);
      const CandidateSearch b(o.learner.candidates, o.search_radius(), o.learner.reachable_candidates, shared);
      const CandidateSearch c(o.learner.candidates, o.search_radius(), o.learner.reachable_candidates, cached);
      const CandidateSearch d(o.learner.candidates, o.search_radius(), o.learner.reachable_candidates, parallel);
      EvalWorkspace wa, wb, wc, wd;
      const RangeSensor sensor(map.world, o.sensor);
      Rng rng(8);
      int compared = 0, near_ties = 0;
      Vec2 pos = map.world->sample_free(rng, 0.2, map.target, 0.0);
      for (int q = 0; q < 400; ++q) {
        // A walk, so the cache is both hit and missed.
        const Vec2 next = pos + rng.uniform(0.0, 0.8) * direction(rng.uniform(0, 6.3));
        pos = map.world->blocked(next) ? map.world->sample_free(rng, 0.2, map.target, 0.0) : next;
        const CandidateChoice ca = a.choose(net, sensor, pos, wa);
        const CandidateChoice cb = b.choose(net, sensor, pos, wb);
        const CandidateChoice cc = c.choose(net, sensor, pos, wc);
        const CandidateChoice cd = d.choose(net, sensor, pos, wd);
        ASSERT_EQ(ca.found, cb.found);
        if (!ca.found) continue;
        ++compared;
        // Threads change nothing: the same bits as the serial shared gather.
        EXPECT_EQ(cb.value, cd.value);
        EXPECT_EQ(cb.candidate, cd.candidate);
        // Per candidate, shared and cached gathers sum over nested supersets
        // of each cutoff ball: the same choice up to rounding on near-ties.
        for (const CandidateChoice* other : {&cb, &cc}) {
          EXPECT_NEAR(ca.value, other->value, 1e-4 * net.max_abs_y());
          if (ca.candidate != other->candidate) {
            const double v_other = net.value(ca.point, wa);
            EXPECT_NEAR(v_other, other->value, 1e-4 * net.max_abs_y()) << name << " " << preset;
            ++near_ties;
          }
        }
      }
      EXPECT_GT(compared, 300);
      // The shared gathers came as lattice rows: the lattice kernel ran.
      EXPECT_GT(wb.search.lattice_count, 100u);
      EXPECT_LE(wb.search.size() - wb.search.lattice_count, 1u);  // and the target neuron, if near
      EXPECT_LE(near_ties, 2 * compared / 50) << name << " " << preset;
    }
  }
}

// A wall 1.1 ahead: the candidate straight ahead (R = 1) is reachable, but
// the robot's sensor (0.3 ahead, checked every 0.1) would meet the wall on
// the way there; reflex-free candidates (reach R + 0.3 - 0.1) leave it out,
// and learning with them meets far fewer reflexes.
TEST(CandidateSearch, ReflexFreeCandidatesKeepTheSensorClear) {
  const MapSpec map = env("env3");
  auto world = std::make_shared<VectorWorld>(Box{{0, 0}, {10, 10}}, std::vector<Obstacle>{RectObstacle{{{6.1, 0}, {7, 10}}}});
  ExperimentOptions o = preset_options("default");
  MapSpec wall;
  wall.name = "wall";
  wall.world = world;
  wall.target = {9.5, 5.0};
  const PrbfNetwork net = make_initial_network(make_network_structure(wall, o), wall, o);  // V grows toward x = 9.5
  const CandidateSearch reach_r(32, 1.0, true, SearchOptions{}, 1.0);
  const CandidateSearch reflex_free(32, 1.0, true, SearchOptions{}, 1.2);
  EXPECT_DOUBLE_EQ(reflex_free.reach(), 1.2);
  EvalWorkspace ws;
  const Vec2 pos{5.0, 5.0};
  const RangeSensor sensor(world, o.sensor);
  const CandidateChoice a = reach_r.choose(net, sensor, pos, ws);
  const CandidateChoice b = reflex_free.choose(net, sensor, pos, ws);
  ASSERT_TRUE(a.found && b.found);
  EXPECT_EQ(a.candidate, 0);  // straight at the wall: the segment to it is free
  EXPECT_NE(b.candidate, 0);
  EXPECT_TRUE(world->segment_free(pos, pos + 1.2 * reflex_free.directions()[b.candidate]));
  EXPECT_FALSE(world->segment_free(pos, pos + 1.2 * reflex_free.directions()[0]));
  // Learning on env3 (the cup), 30 epochs: the model-free preset's training
  // epochs meet hundreds of reflexes (441 with seed 1, measured at stop 32),
  // reflex-free candidates about a sixth as many (72).
  long reflexes[2] = {0, 0};
  for (int f = 0; f < 2; ++f) {
    ExperimentOptions lo = preset_options("model-free");
    lo.learner.reflex_free_candidates = f == 1;
    Learner l(map, make_network_structure(map, lo), lo);
    for (int e = 0; e < 30; ++e) reflexes[f] += l.run_epoch().reflexes;
  }
  std::printf("training reflexes: %ld (reach R), %ld (reflex-free)\n", reflexes[0], reflexes[1]);
  EXPECT_GT(reflexes[0], 50);
  EXPECT_LE(reflexes[1], reflexes[0] / 5);
}

TEST(CandidateSearch, ThreadCountDoesNotChangeARun) {
  const MapSpec map = env("env2");
  ExperimentOptions o = preset_options("default");
  o.search.parallel_threshold = 1;  // parallel at every search
  std::vector<double> ys[2];
  for (int t : {1, 2}) {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, t);
    Learner l(map, make_network_structure(map, o), o);
    for (int e = 0; e < 5; ++e) l.run_epoch();
    ys[t - 1].assign(l.network().ys().begin(), l.network().ys().end());
  }
  EXPECT_EQ(ys[0], ys[1]);
}

}  // namespace
}  // namespace rbfnav
