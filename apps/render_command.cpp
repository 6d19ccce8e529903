// rbfnav render DIR [--out DIR2]: redraws the figures of a run's output
// folder (trajectories, value, learning_curves; PNG and SVG), or the
// learning curves of a sweep's folder, from the files in it.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/figures/learning_curves_figure.hpp"
#include "rbfnav/figures/run_figures.hpp"

namespace rbfnav::app {

namespace {
struct RenderFlags {
  std::string dir;
  std::string out;
  bool no_value_path = false;
};
}  // namespace

Command add_render_command(CLI::App& app) {
  auto f = std::make_shared<RenderFlags>();
  CLI::App* cmd = app.add_subcommand(
      "render", "draw the figures of a train output folder, or the learning curves of a sweep folder");
  cmd->add_option("dir", f->dir, "the folder `rbfnav train` or `rbfnav sweep` wrote")->required();
  cmd->add_option("--out", f->out, "where the figures go (default: DIR itself)")->check(non_empty_path());
  cmd->add_flag("--no-value-path", f->no_value_path, "leave the last path off the value heat map");
  return [f] {
    namespace fs = std::filesystem;
    const fs::path dir(f->dir);
    const std::string out = f->out.empty() ? f->dir : f->out;
    std::vector<std::string> written;
    if (fs::is_regular_file(dir / "sweep.json")) {
      if (!fs::is_regular_file(dir / "summary.csv"))
        throw InputError(f->dir, 0, "the sweep has not finished (no summary.csv): `rbfnav sweep --resume` it first");
      written = write_sweep_figures(f->dir, out);
    } else {
      RunFigureOptions options;
      options.path_on_value = !f->no_value_path;
      written = write_run_figures(load_run_outputs(f->dir), out, options);
    }
    for (const std::string& w : written) std::printf("%s\n", w.c_str());
    return 0;
  };
}

}  // namespace rbfnav::app
