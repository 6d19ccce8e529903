// rbfnav sweep: independent learning runs, one per (seed, parameter
// combination), in parallel; aggregates across seeds (sweep.hpp).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "experiment_flags.hpp"
#include "interrupt.hpp"
#include "mpi_support.hpp"
#include "progress.hpp"
#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/figures/learning_curves_figure.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/world/movingai_map.hpp"
#include "rbfnav/learning/parameters.hpp"
#include "rbfnav/experiment/sweep.hpp"
#include "rbfnav/experiment/sweep_config.hpp"
#include "rbfnav/base/csv_format.hpp"

namespace rbfnav::app {

namespace {

struct SweepFlags {
  std::string map = "env1";
  int epochs = 0;
  CLI::Option* epochs_flag = nullptr;
  std::string seeds = "1";
  int threads = 0;
  std::vector<std::string> grid;
  std::string scen;
  int goals = 3;
  std::string out;
  std::string resume;
  std::string config;
  CLI::Option* map_flag = nullptr;
  CLI::Option* seeds_flag = nullptr;
  bool quiet = false;
  ExperimentFlags experiment;
};

// One --grid flag, KEY=V1,V2,...: an axis of the grid.
SweepAxis grid_axis(const std::string& g) {
  const auto eq = g.find('=');
  if (eq == std::string::npos || eq + 1 >= g.size()) throw OptionError("--grid", "expected KEY=V1,V2,..., got '" + g + "'");
  SweepAxis axis{g.substr(0, eq), {}};
  const std::string rest = g.substr(eq + 1);
  for (std::size_t start = 0;;) {
    const std::size_t comma = rest.find(',', start);
    axis.values.push_back(rest.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return axis;
}

// --scen: a map.target axis of the scenario's goals.
SweepAxis scenario_target_axis(const SweepFlags& f, const SweepSpec& spec) {
  const ExperimentOptions o = options_from(spec.preset, spec.sets);
  const MapSpec map = load_map(spec.map, o.map);
  const auto* grid = dynamic_cast<const GridWorld*>(map.world.get());
  if (!grid) throw OptionError("--scen", "scenario files go with MovingAI grid maps");
  SweepAxis axis{"map.target", {}};
  for (const Vec2 t : scenario_goal_targets(f.scen, *grid, f.goals))
    axis.values.push_back(format_double(t.x) + "," + format_double(t.y));
  return axis;
}

// --seeds into the spec's seed range.
void set_seeds(const SweepFlags& f, SweepSpec& spec) {
  const auto range = parse_seed_range(f.seeds);
  if (!range) throw OptionError("--seeds", "expected A-B or A with unsigned integers, got '" + f.seeds + "'");
  spec.first_seed = range->first;
  spec.last_seed = range->second;
}

// The sweep the flags describe (a new one: --out, with or without --config).
SweepSpec spec_from_flags(const SweepFlags& f) {
  SweepSpec spec;
  if (!f.config.empty()) {
    spec = load_sweep_config(f.config);
    if (f.map_flag->count() > 0) spec.map = f.map;
    if (f.experiment.preset_given()) spec.preset = f.experiment.preset;
    spec.sets.insert(spec.sets.end(), f.experiment.sets.begin(), f.experiment.sets.end());
    if (f.epochs_flag->count() > 0) spec.epochs = f.epochs;
  } else {
    spec.map = f.map;
    spec.preset = f.experiment.preset;
    spec.sets = f.experiment.sets;
    spec.epochs = f.epochs_flag->count() > 0 ? f.epochs : preset_options(spec.preset).epochs;
  }
  if (f.config.empty() || f.seeds_flag->count() > 0) set_seeds(f, spec);
  for (const std::string& g : f.grid) spec.grid.push_back(grid_axis(g));
  if (!f.scen.empty()) spec.grid.insert(spec.grid.begin(), scenario_target_axis(f, spec));
  return spec;
}

// Runs this process's share of the plan into dir (under mpirun: this
// rank's), then, on rank 0, the summary and figures. Exit status: 130 if
// stopped by a signal.
int run_planned_sweep(const SweepFlags& f, const SweepPlan& plan, const std::string& dir) {
  const SweepSpec& spec = plan.spec;
  const std::size_t total = plan.runs.size();
  const int threads = f.threads > 0 ? f.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // While runs run, a signal stops them at their next epoch (each leaves
  // nothing; finished runs are kept); before (maps, fields and networks
  // built for every run) and after (the summary and figures, which
  // `sweep --resume` writes again) the process ends at once.
  Interrupt& interrupt =
      install_interrupt("rbfnav: interrupted outside the runs: stopped (`rbfnav sweep --resume` continues)\n");
  const MpiContext mpi = mpi_start();  // under mpirun: this rank's share of the runs
  Progress progress(static_cast<long>(plan.share({mpi.rank, mpi.size}).size()), f.quiet);
  std::mutex progress_mutex;
  bool complete = run_sweep(
      plan, dir, threads, &interrupt.stop,
      [&](const SweepRun& r, std::size_t n, std::size_t) {
        const std::lock_guard<std::mutex> lock(progress_mutex);  // called from the worker threads
        progress.update(static_cast<long>(n), (mpi.size > 1 ? "runs of rank " + std::to_string(mpi.rank) : "runs") +
                                                  ", last " + r.id);
      },
      {mpi.rank, mpi.size}, &interrupt.in_work);
  complete = mpi_all(mpi, complete);
  if (!complete) {
    if (mpi.rank == 0)
      std::fprintf(stderr, "rbfnav: interrupted: finished runs are kept in %s/runs/; "
                           "`rbfnav sweep --resume %s` runs the rest\n", dir.c_str(), dir.c_str());
    mpi_finish(mpi);
    return 130;
  }
  mpi_gather_runs(mpi, plan, dir);
  if (mpi.rank != 0) {
    mpi_finish(mpi);
    return 0;
  }
  write_sweep_summary(plan, dir);
  write_sweep_figures(dir, dir);
  mpi_finish(mpi);
  std::printf("sweep of %zu runs (%zu combinations x %llu seeds) in %s/: summary.csv, final.json, "
              "learning_curves.png/.svg, runs/\n", total,
              sweep_combinations(spec), static_cast<unsigned long long>(spec.last_seed - spec.first_seed + 1),
              dir.c_str());
  return 0;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto f = std::make_shared<SweepFlags>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "learning runs for every seed and parameter combination, in parallel; summary across seeds");
  cmd->add_option("--config", f->config, "the sweep in a YAML file (map, preset, epochs, seeds, parameters, grid); "
                  "the other flags given add to it or override it");
  f->map_flag = cmd->add_option("--map", f->map, "map file or name")->capture_default_str();
  f->epochs_flag = cmd->add_option("--epochs", f->epochs, "epochs per run (default: the preset's, 50)");
  f->seeds_flag = cmd->add_option("--seeds", f->seeds, "seeds A-B (inclusive) or one seed A")->capture_default_str();
  cmd->add_option("--threads", f->threads, "threads (default: all cores; 1 runs inline)")->check(at_least(0));
  cmd->add_option("--grid", f->grid, "KEY=V1,V2,... : one axis of the parameter grid (repeatable)");
  cmd->add_option("--scen", f->scen,
                  "MovingAI scenario file of the map: adds a map.target axis of its goals (see --goals)");
  cmd->add_option("--goals", f->goals, "targets taken from --scen, spread over its problems")
      ->check(at_least(1))
      ->capture_default_str();
  cmd->add_option("--out", f->out, "output folder")->check(non_empty_path());
  CLI::Option* resume = cmd->add_option(
      "--resume", f->resume,
      "finish the sweep in this folder (its sweep.json): only missing runs; with --seeds A-B, that sweep with "
      "seeds A-B (they must include its own: its finished runs are kept, and the summary covers A-B)");
  cmd->add_flag("--quiet", f->quiet, "no progress lines");
  f->experiment.add_to(*cmd);
  // The folder's sweep.json is the sweep: what would change it is refused
  // (but --seeds, which widens it).
  for (const char* other : {"--config", "--map", "--epochs", "--grid", "--scen", "--goals", "--out", "--preset", "--set"})
    resume->excludes(cmd->get_option(other));
  return [f] {
    SweepSpec spec;
    std::string dir;
    if (!f->resume.empty()) {
      dir = f->resume;
      const std::string path = (std::filesystem::path(dir) / "sweep.json").string();
      spec = parse_sweep_spec(read_file(path), path);
      if (f->seeds_flag->count() > 0) {  // more seeds for the same sweep
        set_seeds(*f, spec);
        widen_sweep_seeds(dir, spec);
      }
    } else {
      if (f->out.empty()) throw OptionError("--out", "a sweep needs an output folder (--out DIR)");
      dir = f->out;
      spec = spec_from_flags(*f);
    }
    return run_planned_sweep(*f, plan_sweep(spec), dir);  // the plan refuses bad keys and values before any output
  };
}

}  // namespace rbfnav::app
