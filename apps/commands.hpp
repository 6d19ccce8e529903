// The subcommands of the rbfnav program. Each registers its flags on the
// app and returns the function that runs it (exit status as returned).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rbfnav::app {

using Command = std::function<int()>;

Command add_train_command(CLI::App& app);
Command add_eval_command(CLI::App& app);
Command add_params_command(CLI::App& app);

}  // namespace rbfnav::app
