// The JSON of an evaluation summary, shared by `eval` and `bench-map`.
#pragma once

#include <nlohmann/json.hpp>

#include "rbfnav/experiment/evaluation_files.hpp"
#include "rbfnav/scoring/evaluation.hpp"

namespace rbfnav::app {

/// eval_summary_json(s) as an object to extend.
inline nlohmann::ordered_json summary_json(const EvalSummary& s) {
  return nlohmann::ordered_json::parse(eval_summary_json(s));
}

}  // namespace rbfnav::app
