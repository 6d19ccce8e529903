// rbfnav: reinforcement learning of robot navigation with a PRBF value
// function. Subcommands: train, eval, params, bench-map, sweep, render.
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "map_search_policy.hpp"
#include "rbfnav/world/map_loader.hpp"

int main(int argc, char** argv) {
  CLI::App app{"rbfnav: a robot learns to reach a target in an unknown 2D map, "
               "its value function a normalized Gaussian RBF network"};
  app.require_subcommand(1);
  const rbfnav::app::Command train = rbfnav::app::add_train_command(app);
  const rbfnav::app::Command eval = rbfnav::app::add_eval_command(app);
  const rbfnav::app::Command params = rbfnav::app::add_params_command(app);
  const rbfnav::app::Command bench_map = rbfnav::app::add_bench_map_command(app);
  const rbfnav::app::Command sweep = rbfnav::app::add_sweep_command(app);
  const rbfnav::app::Command render = rbfnav::app::add_render_command(app);
  rbfnav::set_map_search_path(rbfnav::app::program_map_search_path());
  if (int status = 0; !rbfnav::app::parse_command_line(app, argc, argv, &status)) return status;
  try {
    if (app.got_subcommand("train")) return train();
    if (app.got_subcommand("eval")) return eval();
    if (app.got_subcommand("params")) return params();
    if (app.got_subcommand("bench-map")) return bench_map();
    if (app.got_subcommand("sweep")) return sweep();
    if (app.got_subcommand("render")) return render();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rbfnav: error: %s\n", rbfnav::app::one_line(e.what()).c_str());
    return 1;
  }
  return 1;
}
