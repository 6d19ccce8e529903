// The greedy search of a learning step (paper section 3, step 1): V at K
// points on the circle of radius R around the robot (R: the distance it
// covers until the next learning step); the best gives the new direction.
//
// How V is evaluated there (SearchOptions):
//  - per candidate: K truncated evaluations, K spatial queries;
//  - shared gather (default): one query of radius R + cutoff (+ margin)
//    around the robot finds every neuron any candidate needs; a batched
//    float kernel evaluates all K against that one set. A superset of each
//    candidate's cutoff ball, so the truncation bound still holds. From the
//    lattice index of a complete layout the gather comes as lattice rows,
//    and the lattice kernel (lattice_gaussian_sums.hpp: one exponential per
//    column and row, not per neuron; 2.7x the general kernel on the default
//    gather) sums them; the target neuron, off the lattice, goes through the
//    general kernel. Otherwise (KD-tree, pruned layouts) the general one.
//  - cache: the gathered set is kept in the EvalWorkspace and reused while
//    |robot - its origin| <= margin (then it still covers every candidate's
//    ball); y and w are recopied when the network changed since.
//  - parallel: with candidates x neighbours >= the threshold, TBB evaluates
//    blocks of candidates in parallel. Each candidate's sums are the same
//    bits as in the serial path (the kernel's order does not depend on the
//    split), so results do not depend on the number of threads.
#pragma once

#include <vector>

#include "rbfnav/learning/options.hpp"
#include "rbfnav/network/prbf_network.hpp"
#include "rbfnav/world/range_sensor.hpp"

namespace rbfnav {

/// The search's result: point in map units; candidate indexes directions();
/// heading in radians, [0, 2 pi).
struct CandidateChoice {
  bool found = false;    ///< false if no candidate was admissible
  int candidate = -1;    ///< index of the chosen one (angle 2 pi i / K)
  Vec2 point;            ///< the chosen candidate
  double value = 0.0;    ///< V there
  double heading = 0.0;  ///< radians, from the robot to the chosen point
};

class CandidateSearch {
 public:
  /// k candidates at angles 2 pi i / k (i = 0 .. k-1) on a circle of radius r
  /// (map units; the learner's R). reachable_only: skip candidates the
  /// straight segment to which is not free; reach (map units, >= radius;
  /// 0: radius): how far along the candidate's direction that segment
  /// goes (ExperimentOptions::candidate_reach()). Keeps a copy of options.
  CandidateSearch(int k, double radius, bool reachable_only, SearchOptions options = {}, double reach = 0.0);

  /// The admissible candidate of largest V; ties go to the lowest angle:
  /// admissible(), then choose_admissible(). net and sensor are only read
  /// during the call (nothing is kept); ws is scratch, and its `search`
  /// gather stays there as the cache (SearchOptions::cache_margin): one ws
  /// per thread.
  CandidateChoice choose(const PrbfNetwork& net, const RangeSensor& sensor, Vec2 pos, EvalWorkspace& ws,
                         double clearance_hint = 0.0) const {
    admissible(sensor, pos, ws, clearance_hint);
    return choose_admissible(net, pos, ws);
  }
  /// The admissible candidates at pos into ws.candidate (indexes, in
  /// order): inside the map's bounds and, with reachable_only, reached by
  /// the sensor's ray toward them out to reach(). clearance_hint: a known
  /// lower bound on the sensor's proximity reading at pos; where it exceeds
  /// reach() every candidate is reachable and inside the bounds, and the
  /// rays are not cast (same result). pos and the hint in map units.
  void admissible(const RangeSensor& sensor, Vec2 pos, EvalWorkspace& ws, double clearance_hint = 0.0) const;
  /// The candidate of ws.candidate of largest V (found = false if none).
  CandidateChoice choose_admissible(const PrbfNetwork& net, Vec2 pos, EvalWorkspace& ws) const;

  /// k unit vectors, candidate i's at angle 2 pi i / k; valid while the search lives.
  const std::vector<Vec2>& directions() const { return directions_; }
  /// R, map units.
  double radius() const { return radius_; }
  /// The reachability segment's length, map units (>= R).
  double reach() const { return reach_; }
  const SearchOptions& options() const { return options_; }

 private:
  // V at the admissible candidates ws.candidate, into ws.num / ws.den (or values).
  void evaluate_shared(const PrbfNetwork& net, Vec2 pos, EvalWorkspace& ws) const;

  std::vector<Vec2> directions_;
  std::vector<double> angles_;
  double radius_;
  double reach_;
  bool reachable_only_;
  SearchOptions options_;
};

}  // namespace rbfnav
