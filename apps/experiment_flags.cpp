#include "experiment_flags.hpp"

#include "rbfnav/error.hpp"
#include "rbfnav/parameters.hpp"

namespace rbfnav::app {

void ExperimentFlags::add_to(CLI::App& cmd) {
  preset_flag = cmd.add_option("--preset", preset, "parameter preset: default (learns) or paper (the paper's rules)")
                    ->capture_default_str();
  cmd.add_option("--set", sets, "override one parameter, KEY=VALUE (repeatable; `rbfnav params` lists keys)");
}

ExperimentOptions ExperimentFlags::options() const {
  ExperimentOptions o = preset_options(preset);
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw OptionError(s, "--set needs KEY=VALUE");
    set_parameter(o, s.substr(0, eq), s.substr(eq + 1));
  }
  return o;
}

}  // namespace rbfnav::app
