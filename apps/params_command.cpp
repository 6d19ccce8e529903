#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "experiment_flags.hpp"
#include "rbfnav/learning/parameters.hpp"

namespace rbfnav::app {

Command add_params_command(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  auto flags = std::make_shared<ExperimentFlags>();
  CLI::App* cmd = app.add_subcommand("params", "list every parameter (KEY = VALUE of a preset)");
  cmd->add_flag("--markdown", *markdown, "the README's table: meaning, defaults, paper values");
  flags->add_to(*cmd);
  return [markdown, flags] {
    if (*markdown) {
      std::fputs(parameter_table_markdown().c_str(), stdout);
      return 0;
    }
    const ExperimentOptions o = flags->options();
    for (const ParameterInfo& p : parameter_table())
      std::printf("%s = %s\n", p.key.c_str(), get_parameter(o, p.key).c_str());
    return 0;
  };
}

}  // namespace rbfnav::app
