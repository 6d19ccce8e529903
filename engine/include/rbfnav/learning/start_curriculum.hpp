// A reverse curriculum of start points: epochs start near the
// target first and farther out as learning succeeds, so that correct
// values grow outward from the target the way value iteration would grow
// them, instead of the robot being dropped into a maze's far dead ends
// before anything near the target is known.
//
// Starts are drawn uniformly among the free points whose any-angle shortest
// path to the target (shortest_path.hpp) is at most the current radius (and
// that satisfy learner.start_clearance and learner.start_min_distance). An
// epoch succeeds if it reaches the target within the evaluation's budget
// (eval.budget_factor x shortest + eval.budget_extra_steps x R). After
// curriculum.window epochs at one radius with at least
// curriculum.success_rate of them successful, the radius grows by
// curriculum.growth; once it reaches the farthest point of the map, starts
// are drawn from the whole map as without a curriculum.
//
// The shortest paths are the experimenter's knowledge of the map, used
// only to place the robot; the robot itself still learns from its own
// sensing and rewards.
//
// Thread safety: one per run (its state changes with every epoch).
#pragma once

#include <memory>

#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/world/shortest_path.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {

class Rng;

/// What the curriculum takes of an experiment's options.
struct StartCurriculumOptions {
  // Every field is filled by from(): the values are the parameter table's,
  // not repeated here.
  CurriculumOptions curriculum;      ///< curriculum.*
  double start_clearance = 0;  ///< learner.start_clearance, map units
  double start_min_distance = 0;  ///< learner.start_min_distance, map units
  // An epoch's success: a path within budget_factor * shortest +
  // budget_extra_steps * R (eval.*).
  double budget_factor = 0;
  double budget_extra_steps = 0;
  double search_radius = 0;  ///< R, map units

  static StartCurriculumOptions from(const ExperimentOptions& options);
};

class StartCurriculum {
 public:
  /// The curriculum on `map` (copied; its world is shared). field: the
  /// map's any-angle field (AnyAngleField::for_map), shared.
  StartCurriculum(const MapSpec& map, const StartCurriculumOptions& options,
                  std::shared_ptr<const AnyAngleField> field);

  /// The current radius (map units, shortest-path distance to the target).
  double radius() const { return radius_; }
  /// True once the radius reaches the farthest reachable point.
  bool complete() const { return radius_ >= farthest_; }
  /// The farthest shortest-path distance of the map (map units).
  double farthest() const { return farthest_; }

  /// A start for the next epoch, drawn from rng. Throws std::runtime_error
  /// if none can be drawn.
  Vec2 draw(Rng& rng) const;
  /// Counts an epoch that started at stats.start; may grow the radius.
  void record(const EpisodeStats& stats);

  /// Its whole state between epochs, for checkpoints.
  CurriculumState state() const { return {radius_, epochs_, successes_}; }
  void restore(const CurriculumState& s);

 private:
  MapSpec map_;
  StartCurriculumOptions options_;
  std::shared_ptr<const AnyAngleField> field_;
  double farthest_ = 0.0;
  double radius_ = 0.0;
  int epochs_ = 0;
  int successes_ = 0;
};

}  // namespace rbfnav
