// The flags shared by the subcommands that set up an experiment: --preset
// and --set key=value, applied in that order on top of the preset.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rbfnav/learning/options.hpp"

namespace rbfnav::app {

struct ExperimentFlags {
  std::string preset = "default";
  std::vector<std::string> sets;
  CLI::Option* preset_flag = nullptr;

  /// --preset was given on the command line.
  bool preset_given() const { return preset_flag && preset_flag->count() > 0; }

  void add_to(CLI::App& cmd);
  /// The preset with every --set applied (throws OptionError on a bad one).
  ExperimentOptions options() const;
  /// Every --set applied to `o` (throws OptionError on a bad one).
  void apply_sets(ExperimentOptions& o) const;
};

}  // namespace rbfnav::app
