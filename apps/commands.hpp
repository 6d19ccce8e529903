// The subcommands of the rbfnav program. Each registers its flags on the
// app and returns the function that runs it (exit status as returned).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace rbfnav::app {

using Command = std::function<int()>;

/// CLI11 would wrap "-5" into a huge unsigned value: refuse a sign instead.
inline CLI::Validator unsigned_integer() {
  return CLI::Validator(
      [](std::string& s) {
        return s.empty() || s.find_first_not_of("0123456789") != std::string::npos
                   ? std::string("expected an unsigned integer, got '") + s + "'"
                   : std::string();
      },
      "UINT");
}

Command add_train_command(CLI::App& app);
Command add_eval_command(CLI::App& app);
Command add_params_command(CLI::App& app);
Command add_bench_map_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_render_command(CLI::App& app);

}  // namespace rbfnav::app
