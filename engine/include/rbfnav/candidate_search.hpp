// The greedy search of a learning step (paper section 3, step 1): V at K
// points on the circle of radius R around the robot (R: the distance it
// covers until the next learning step); the best gives the new direction.
#pragma once

#include <vector>

#include "rbfnav/prbf_network.hpp"
#include "rbfnav/world.hpp"

namespace rbfnav {

struct CandidateChoice {
  bool found = false;  ///< false if no candidate was admissible
  Vec2 point;          ///< the chosen candidate
  double value = 0.0;  ///< V there
  double heading = 0.0;  ///< radians, from the robot to the chosen point
};

class CandidateSearch {
 public:
  /// k candidates at angles 2 pi i / k (i = 0 .. k-1) on a circle of radius r.
  /// reachable_only: skip candidates the straight segment to which is not free.
  CandidateSearch(int k, double radius, bool reachable_only);

  /// The admissible candidate of largest V; ties go to the lowest angle.
  /// Candidates outside the world's bounds are never admissible.
  CandidateChoice choose(const PrbfNetwork& net, const World& world, Vec2 pos,
                         EvalWorkspace& ws) const;

  const std::vector<Vec2>& directions() const { return directions_; }
  double radius() const { return radius_; }

 private:
  std::vector<Vec2> directions_;
  std::vector<double> angles_;
  double radius_;
  bool reachable_only_;
};

}  // namespace rbfnav
