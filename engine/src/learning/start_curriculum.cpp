#include "rbfnav/learning/start_curriculum.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rbfnav/base/rng.hpp"

namespace rbfnav {

StartCurriculumOptions StartCurriculumOptions::from(const ExperimentOptions& o) {
  return {o.curriculum,         o.learner.start_clearance, o.learner.start_min_distance, o.eval.budget_factor,
          o.eval.budget_extra_steps, o.search_radius()};
}

StartCurriculum::StartCurriculum(const MapSpec& map, const StartCurriculumOptions& options,
                                 std::shared_ptr<const AnyAngleField> field)
    : map_(map), options_(options), field_(std::move(field)) {
  const Raster& r = field_->raster();
  for (int j = 0; j < r.ny; ++j)
    for (int i = 0; i < r.nx; ++i) {
      const double d = field_->node_distance(i, j);
      if (std::isfinite(d)) farthest_ = std::max(farthest_, d);
    }
  radius_ = std::min(options_.curriculum.initial_radius, farthest_);
}

Vec2 StartCurriculum::draw(Rng& rng) const {
  const StartCurriculumOptions& l = options_;
  const World& world = *map_.world;
  if (complete()) return world.sample_free(rng, l.start_clearance, map_.target, l.start_min_distance);
  // Within the radius of shortest path lies within that Euclidean distance:
  // draw in the box around the target, keep what the field allows.
  const Box b = world.bounds();
  const Vec2 t = map_.target;
  const Box box{{std::max(b.lo.x, t.x - radius_), std::max(b.lo.y, t.y - radius_)},
                {std::min(b.hi.x, t.x + radius_), std::min(b.hi.y, t.y + radius_)}};
  for (int tries = 0; tries < 100000; ++tries) {
    const Vec2 p{rng.uniform(box.lo.x, box.hi.x), rng.uniform(box.lo.y, box.hi.y)};
    if (world.blocked(p) || distance(p, t) < l.start_min_distance) continue;
    if (world.clearance(p) < l.start_clearance || !world.same_component(p, t)) continue;
    if (field_->distance(p) <= radius_) return p;
  }
  throw std::runtime_error("curriculum: no free start within " + std::to_string(radius_) +
                           " of the target (curriculum.initial_radius too small for learner.start_min_distance?)");
}

void StartCurriculum::record(const EpisodeStats& stats) {
  if (complete()) return;
  const StartCurriculumOptions& e = options_;
  double shortest = field_->distance(stats.start);
  if (!std::isfinite(shortest)) shortest = stats.straight_line;
  const double budget = e.budget_factor * shortest + e.budget_extra_steps * e.search_radius;
  ++epochs_;
  if (stats.reached && stats.path_length <= budget) ++successes_;
  const CurriculumOptions& c = options_.curriculum;
  if (epochs_ >= c.window) {
    if (successes_ >= c.success_rate * epochs_) radius_ = std::min(radius_ * c.growth, farthest_);
    epochs_ = 0;
    successes_ = 0;
  }
}

void StartCurriculum::restore(const CurriculumState& s) {
  radius_ = s.radius;
  epochs_ = s.epochs;
  successes_ = s.successes;
}

}  // namespace rbfnav
