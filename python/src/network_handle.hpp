// What the Python Network holds: a PrbfNetwork with the map and options it
// was built for, the robot's sensor on that map and the learner's greedy
// candidate search, so that value() and greedy() answer as training and
// evaluation do.
#pragma once

#include <memory>

#include "rbfnav/learning/candidate_search.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/network/prbf_network.hpp"
#include "rbfnav/world/map_spec.hpp"
#include "rbfnav/world/range_sensor.hpp"

namespace rbfnav::python {

struct NetworkHandle {
  NetworkHandle(std::shared_ptr<const MapSpec> map_, ExperimentOptions options_, PrbfNetwork net_)
      : map(std::move(map_)),
        options(std::move(options_)),
        net(std::move(net_)),
        sensor(map->world, options.sensor),
        search(options.learner.candidates, options.search_radius(), options.learner.reachable_candidates,
               options.search, options.candidate_reach()) {}
  std::shared_ptr<const MapSpec> map;
  ExperimentOptions options;  ///< validated
  PrbfNetwork net;
  RangeSensor sensor;
  CandidateSearch search;
  EvalWorkspace ws;  ///< the calls hold the GIL: one at a time
};

/// The options of a preset with KEY=VALUE assignments, validated.
ExperimentOptions validated_options(const std::string& preset, const std::vector<std::string>& assignments);

}  // namespace rbfnav::python
