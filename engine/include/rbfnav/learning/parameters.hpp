// The parameter table: every option of ExperimentOptions under one key
// ("learner.eta"), written once (parameters.cpp): its meaning, the paper's
// value, its value in each preset, its range, and whether it shapes the
// network structure. It drives presets, validate()'s range checks,
// `--set key=value`, the experiment and model files and the README's table.
// The field itself (options.hpp) holds the type and the paper preset's value.
//
// Thread safety: the table is built once, on first use (thread-safe static), then
// read only.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rbfnav/learning/options.hpp"

namespace rbfnav {

/// The values a numeric parameter may take: lo <= v <= hi, each bound open
/// or closed; every value must be finite. Integers always have closed bounds.
struct ParameterRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
};

struct ParameterInfo {
  std::string key;
  std::string meaning;
  std::string paper;  ///< the paper's value, or "" where it gives none
  /// The value in each preset, as text (the paper preset's is the field's
  /// initialiser): model-free departs from paper, mapping from model-free.
  std::string paper_preset, model_free_preset, mapping_preset;
  std::optional<ParameterRange> range;  ///< numbers only; none: any value
  /// The parameter shapes the network structure (centres, widths, index,
  /// cutoff): runs that agree on all of these share one structure. Every
  /// parameter of the map, network, robot and search groups.
  bool structural = false;
};

/// Every parameter, in a fixed order. A static: the reference stays valid
/// for the life of the program.
const std::vector<ParameterInfo>& parameter_table();

/// Sets one parameter from text; throws OptionError for an unknown key (with
/// the nearest key where one is close) or a value that does not parse (range
/// checks are validate()'s).
void set_parameter(ExperimentOptions& options, const std::string& key, const std::string& value);

/// Applies "KEY=VALUE": OptionError naming the text if it is not of that
/// form, else as set_parameter.
void set_parameter_assignment(ExperimentOptions& options, const std::string& assignment);

/// The named preset with the assignments ("KEY=VALUE") applied in order:
/// what every caller composing a preset and overrides uses. Not validated.
ExperimentOptions options_from(const std::string& preset, const std::vector<std::string>& assignments);

/// True for the keys an evaluation of a saved model may set, eval.* and
/// potential.* (the rest is the model's).
bool evaluation_key(const std::string& key);
/// The value of one parameter as text (round-trips through set_parameter).
/// Throws OptionError for an unknown key.
std::string get_parameter(const ExperimentOptions& options, const std::string& key);

/// All parameters as key -> text, in table order when iterated by the table.
std::map<std::string, std::string> parameter_values(const ExperimentOptions& options);

/// The table's range checks: OptionError naming the first parameter, in
/// table order, out of its range (validate() calls it, then checks what
/// relates one parameter to another).
void check_parameter_ranges(const ExperimentOptions& options);

/// The README's parameter table in Markdown: key, meaning, the three presets, paper value.
std::string parameter_table_markdown();

}  // namespace rbfnav
