#include "rbfnav/candidate_search.hpp"

#include <cmath>
#include <numbers>

namespace rbfnav {

CandidateSearch::CandidateSearch(int k, double radius, bool reachable_only)
    : radius_(radius), reachable_only_(reachable_only) {
  for (int i = 0; i < k; ++i) {
    const double a = 2.0 * std::numbers::pi * i / k;
    angles_.push_back(a);
    directions_.push_back(direction(a));
  }
}

CandidateChoice CandidateSearch::choose(const PrbfNetwork& net, const World& world, Vec2 pos,
                                        EvalWorkspace& ws) const {
  CandidateChoice best;
  const Box bounds = world.bounds();
  for (std::size_t i = 0; i < directions_.size(); ++i) {
    const Vec2 c = pos + radius_ * directions_[i];
    if (!bounds.contains(c)) continue;
    if (reachable_only_ && !world.segment_free(pos, c)) continue;
    const double v = net.value(c, ws);
    if (!best.found || v > best.value) {
      best.found = true;
      best.point = c;
      best.value = v;
      best.heading = angles_[i];
    }
  }
  return best;
}

}  // namespace rbfnav
