// The parameter table: every option of ExperimentOptions under one key
// ("learner.eta"), with its meaning and the paper's value. It drives
// `--set key=value`, the model files and the README's table, so a key is
// written in one place only.
//
// Thread safety: the table is built once, on first use (thread-safe static), then
// read only.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "rbfnav/learning/options.hpp"

namespace rbfnav {

struct ParameterInfo {
  std::string key;
  std::string meaning;
  std::string paper;  ///< the paper's value, or "" where it gives none
};

/// Every parameter, in a fixed order. A static: the reference stays valid
/// for the life of the program.
const std::vector<ParameterInfo>& parameter_table();

/// Sets one parameter from text; throws OptionError for an unknown key or a
/// value that does not parse (range checks are validate()'s).
void set_parameter(ExperimentOptions& options, const std::string& key, const std::string& value);

/// Applies "KEY=VALUE" (as --set gives it): OptionError naming the text if
/// it is not of that form, else as set_parameter.
void set_parameter_assignment(ExperimentOptions& options, const std::string& assignment);

/// The value of one parameter as text (round-trips through set_parameter).
/// Throws OptionError for an unknown key.
std::string get_parameter(const ExperimentOptions& options, const std::string& key);

/// All parameters as key -> text, in table order when iterated by the table.
std::map<std::string, std::string> parameter_values(const ExperimentOptions& options);

/// The README's parameter table in Markdown: key, meaning, default, paper preset, paper value.
std::string parameter_table_markdown();

}  // namespace rbfnav
