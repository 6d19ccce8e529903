// What the robot may know: two maps that differ only where its sensor can
// never reach (a free pocket inside a ring of walls in one, solid rock in
// the other; both unreachable from the target) must give byte-identical
// training outputs, for every preset and the options that build on them.
// The control: with the sensor's line of sight off (scans see through walls,
// as graph planning's did before it mapped from rays), they must differ.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <limits>

#include "rbfnav/scoring/dstar_lite_robot.hpp"
#include "rbfnav/experiment/evaluation_files.hpp"
#include "rbfnav/scoring/evaluation.hpp"
#include "rbfnav/experiment/experiment.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/world/text_map.hpp"
#include "file_helpers.hpp"

namespace rbfnav {
namespace {

using testing::slurp;

// env1's room and wall, and the ring (walls 1 thick) around [5, 9] x [5, 9].
const char* kRoom = "bounds 0 0 20 20\ntarget 17 10\nrect 11 5 13 15\n";
const char* kRing = "rect 3 3 10 4\nrect 3 9 10 10\nrect 3 3 4 10\nrect 9 3 10 10\n";

MapSpec pocket_map() { return parse_text_map(std::string("name hidden\n") + kRoom + kRing, "pocket"); }
MapSpec rock_map() {
  return parse_text_map(std::string("name hidden\n") + kRoom + kRing + "rect 4 4 9 9\n", "rock");
}

const char* const kOutputs[] = {"metrics.csv", "trajectories.csv", "value_before.csv", "value_after.csv", "model.bin"};

// Trains both maps with o into fresh folders; true if every output is the same.
bool same_outputs(const ExperimentOptions& o, const std::string& tag, std::string* first_difference) {
  namespace fs = std::filesystem;
  const fs::path base = fs::temp_directory_path() / ("rbfnav_hidden_" + tag);
  fs::remove_all(base);
  run_training(pocket_map(), o, (base / "pocket").string());
  run_training(rock_map(), o, (base / "rock").string());
  bool same = true;
  for (const char* f : kOutputs) {
    const std::string a = slurp(base / "pocket" / f), b = slurp(base / "rock" / f);
    EXPECT_GT(a.size(), 10u) << tag << " " << f;
    if (a != b && same) {
      same = false;
      if (first_difference) *first_difference = f;
    }
  }
  fs::remove_all(base);
  return same;
}

TEST(HiddenWall, MapsThatDifferOnlyOutOfSightTrainTheSame) {
  ASSERT_FALSE(pocket_map().world->blocked({6.5, 6.5}));
  ASSERT_TRUE(rock_map().world->blocked({6.5, 6.5}));
  struct Variant {
    const char* preset;
    const char* tag;
    void (*tweak)(ExperimentOptions&);
  };
  const Variant variants[] = {
      {"paper", "paper", [](ExperimentOptions&) {}},
      {"model-free", "model-free", [](ExperimentOptions&) {}},
      {"mapping", "mapping", [](ExperimentOptions&) {}},
      {"default", "default", [](ExperimentOptions&) {}},
      {"mapping", "mapping-dyna", [](ExperimentOptions& o) { o.learner.planning_sweeps = 1; }},
      {"model-free", "model-free-curriculum", [](ExperimentOptions& o) { o.curriculum.enabled = true; }},
      {"model-free", "model-free-replay", [](ExperimentOptions& o) { o.learner.replay_budget = 5.0; }},
      {"model-free", "model-free-batched-replay",
       [](ExperimentOptions& o) {
         o.learner.replay_budget = 5.0;
         o.learner.replay_batch = 64;
       }},
      {"model-free", "model-free-best-target-replay",
       [](ExperimentOptions& o) {
         o.learner.replay_budget = 5.0;
         o.learner.replay_target = ReplayTarget::Best;
       }},
      {"model-free", "model-free-replay-during-epochs",
       [](ExperimentOptions& o) {
         o.learner.replay_budget = 5.0;
         o.learner.replay_interval = 20;
       }},
      {"model-free", "model-free-uniform-replay",
       [](ExperimentOptions& o) {
         o.learner.replay_budget = 5.0;
         o.learner.replay_order = ReplayOrder::Uniform;
       }},
      {"model-free", "model-free-path-replay-reflex-backup",
       [](ExperimentOptions& o) {
         o.learner.path_replay = 1;
         o.learner.reflex_backup = 1.0;
       }},
  };
  for (const Variant& v : variants) {
    ExperimentOptions o = preset_options(v.preset);
    o.epochs = 12;
    o.seed = 7;
    o.eval.starts = 10;
    v.tweak(o);
    validate(o);
    std::string differs;
    EXPECT_TRUE(same_outputs(o, v.tag, &differs)) << v.tag << ": " << differs << " differs";
  }
}

TEST(HiddenWall, SeeingThroughWallsTellsThemApart) {
  // The control: with the sensor's line of sight off, scans report the
  // ring's inside as the map has it, and the mapping preset's values differ.
  // (With learner.exploit_final_plan the last plan gives every cell without
  // a known way to the target the lowest value beside it, the pocket's
  // inside as the rock's: the final values then coincide, so the control
  // reads the learning plan's.)
  ExperimentOptions o = preset_options("mapping");
  o.epochs = 12;
  o.seed = 7;
  o.eval.starts = 10;
  o.sensor.line_of_sight = false;
  o.learner.exploit_final_plan = false;
  validate(o);
  std::string differs;
  EXPECT_FALSE(same_outputs(o, "see-through", &differs));
}

// The D* Lite baseline's paths over 30 training starts and 10 evaluation
// starts, with what it mapped, as one string.
std::string dstar_lite_paths(const MapSpec& map, const ExperimentOptions& o) {
  const RangeSensor sensor(map.world, o.sensor);
  DStarLiteRobot robot(sensor, map.target, DStarLiteOptions::from(o));
  Rng rng(3, 0);
  std::string out;
  Trajectory path;
  for (const Vec2& start : draw_starts(map, o, 30, 9)) {
    const EpisodeStats s = robot.run(start, {200000, std::numeric_limits<double>::infinity()}, rng, &path);
    out += std::to_string(s.reached) + " " + std::to_string(s.reflexes) + "\n";
  }
  for (const Vec2& p : path) out += std::to_string(p.x) + "," + std::to_string(p.y) + "\n";
  out += rollout_paths_csv(evaluate_dstar_lite(map, o, 4, nullptr, &robot));
  return out + std::to_string(robot.blocked_cells());
}

TEST(HiddenWall, DStarLiteBaselineSensesOnlyWhatItSees) {
  ExperimentOptions o = preset_options("mapping");
  o.eval.starts = 10;
  const std::string pocket = dstar_lite_paths(pocket_map(), o), rock = dstar_lite_paths(rock_map(), o);
  EXPECT_GT(pocket.size(), 1000u);
  EXPECT_EQ(pocket, rock);
  // The control: seeing through walls, it blocks the rock's inside too.
  o.sensor.line_of_sight = false;
  const std::string pocket_seen = dstar_lite_paths(pocket_map(), o), rock_seen = dstar_lite_paths(rock_map(), o);
  EXPECT_NE(pocket_seen.substr(pocket_seen.rfind('\n')), rock_seen.substr(rock_seen.rfind('\n')));
}

}  // namespace
}  // namespace rbfnav
