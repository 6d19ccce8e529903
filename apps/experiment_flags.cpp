#include "experiment_flags.hpp"

#include "rbfnav/learning/parameters.hpp"

namespace rbfnav::app {

void ExperimentFlags::add_to(CLI::App& cmd) {
  preset_flag = cmd.add_option("--preset", preset, "parameter preset: paper (the paper's rules), model-free (TD on its own transitions), mapping (plans on the map its range sensor builds) or default (= mapping)")
                    ->capture_default_str();
  cmd.add_option("--set", sets, "override one parameter, KEY=VALUE (repeatable; `rbfnav params` lists keys)");
}

ExperimentOptions ExperimentFlags::options() const {
  return options_from(preset, sets);
}

void ExperimentFlags::apply_sets(ExperimentOptions& o) const {
  for (const std::string& s : sets) set_parameter_assignment(o, s);
}

}  // namespace rbfnav::app
