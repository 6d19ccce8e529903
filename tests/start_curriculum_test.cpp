// The reverse curriculum: starts within the radius of shortest path, the
// radius growing only after a window of successful epochs.
#include <gtest/gtest.h>

#include <string>

#include "rbfnav/learning/learner.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/world/shortest_path.hpp"
#include "rbfnav/learning/start_curriculum.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {
namespace {

MapSpec shipped(const std::string& name) { return load_text_map(std::string(RBFNAV_TEST_MAPS_DIR) + "/" + name + ".map"); }

TEST(StartCurriculum, StartsWithinTheRadiusWhichGrowsAfterSuccessfulWindows) {
  const MapSpec map = shipped("env3");
  ExperimentOptions o = preset_options("default");
  o.curriculum.enabled = true;
  o.curriculum.initial_radius = 4.0;
  o.curriculum.window = 5;
  o.curriculum.success_rate = 0.8;
  validate(o);
  auto field = std::make_shared<const AnyAngleField>(AnyAngleField::for_map(map));
  StartCurriculum c(map, StartCurriculumOptions::from(o), field);
  EXPECT_DOUBLE_EQ(c.radius(), 4.0);
  EXPECT_GT(c.farthest(), 20.0);
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const Vec2 p = c.draw(rng);
    EXPECT_LE(field->distance(p), 4.0);
    EXPECT_GE(distance(p, map.target), o.learner.start_min_distance);
    EXPECT_GE(map.world->clearance(p), o.learner.start_clearance);
  }
  // A failing epoch (not reached) in a window of 5 at 0.8: 4 of 5 still step out.
  EpisodeStats ok;
  ok.start = {16.0, 10.0};
  ok.reached = true;
  ok.path_length = 2.0;
  EpisodeStats failed = ok;
  failed.reached = false;
  for (int i = 0; i < 4; ++i) c.record(ok);
  c.record(failed);
  EXPECT_DOUBLE_EQ(c.radius(), 4.0 * o.curriculum.growth);
  // Two failures in the next window: it stays.
  for (int i = 0; i < 3; ++i) c.record(ok);
  c.record(failed);
  c.record(failed);
  EXPECT_DOUBLE_EQ(c.radius(), 4.0 * o.curriculum.growth);
  // Too long a path is a failure too (over the evaluation's budget).
  EpisodeStats slow = ok;
  slow.path_length = 1000.0;
  for (int i = 0; i < 5; ++i) c.record(slow);
  EXPECT_DOUBLE_EQ(c.radius(), 4.0 * o.curriculum.growth);
  // The state round-trips.
  const CurriculumState s{9.0, 2, 1};
  c.restore(s);
  EXPECT_EQ(c.state().radius, 9.0);
  EXPECT_EQ(c.state().epochs, 2);
  EXPECT_EQ(c.state().successes, 1);
  // Once the radius covers the map, starts come from all of it.
  for (int i = 0; i < 30 && !c.complete(); ++i)
    for (int k = 0; k < 5; ++k) c.record(ok);
  EXPECT_TRUE(c.complete());
  double farthest = 0.0;
  for (int i = 0; i < 200; ++i) farthest = std::max(farthest, field->distance(c.draw(rng)));
  EXPECT_GT(farthest, 15.0);
}

TEST(StartCurriculum, LearnerEpochsStartNearTheTargetFirst) {
  const MapSpec map = shipped("env3");
  ExperimentOptions o = preset_options("default");
  o.curriculum.enabled = true;
  o.curriculum.initial_radius = 3.0;
  validate(o);
  Learner learner(map, make_network_structure(map, o), o);
  const AnyAngleField field = AnyAngleField::for_map(map);
  for (int e = 0; e < o.curriculum.window; ++e) EXPECT_LE(field.distance(learner.run_epoch().start), 3.0) << e;
  ASSERT_TRUE(learner.curriculum_state().has_value());
}

}  // namespace
}  // namespace rbfnav
